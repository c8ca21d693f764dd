#include "checks/gap_check.hpp"

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>
#include <boost/iterator/counting_iterator.hpp>

#include <algorithm>
#include <set>

namespace fg {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using PointMap = CGAL::Pointer_property_map<Point>::type;
using TraitsBase = CGAL::Search_traits_3<Kernel>;
using Traits = CGAL::Search_traits_adapter<std::size_t, PointMap, TraitsBase>;
using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
using Tree = Search::Tree;
using Distance = Search::Distance;

}  // namespace

std::vector<RegionGap> region_gaps(const Network& network) {
  const auto nr = static_cast<std::size_t>(network.regions.size());
  std::vector<std::vector<Index>> points_of(nr);
  std::vector<Index> owner(static_cast<std::size_t>(network.num_points()), -1);
  std::set<std::pair<Index, Index>> sharing;
  for (const Element& e : network.elements)
    for (Index p : e.points) {
      Index& o = owner[static_cast<std::size_t>(p)];
      if (o == e.region) continue;
      if (o >= 0) sharing.insert({std::min(o, e.region), std::max(o, e.region)});
      // A point shared by two regions is listed under the first; the pair is skipped anyway.
      if (o < 0) {
        o = e.region;
        points_of[static_cast<std::size_t>(e.region)].push_back(p);
      }
    }

  std::vector<RegionGap> gaps;
  for (std::size_t a = 0; a < nr; ++a) {
    if (points_of[a].empty()) continue;
    std::vector<Point> xyz;
    for (Index p : points_of[a]) {
      const auto x = network.points.col(p);
      xyz.emplace_back(x[0], x[1], x[2]);
    }
    const PointMap map(xyz.data());
    Tree tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(xyz.size()),
              Tree::Splitter(), Traits(map));
    const Distance distance(map);
    for (std::size_t b = a + 1; b < nr; ++b) {
      if (points_of[b].empty() || sharing.count({static_cast<Index>(a), static_cast<Index>(b)})) continue;
      RegionGap gap{static_cast<Index>(a), static_cast<Index>(b), -1, -1, std::numeric_limits<double>::infinity()};
      for (Index q : points_of[b]) {
        const auto x = network.points.col(q);
        const Search search(tree, Point(x[0], x[1], x[2]), 1, 0.0, true, distance);
        const auto nearest = search.begin();
        const double d = std::sqrt(nearest->second);  // the search reports squared distances
        if (d < gap.distance) gap = {gap.region_a, gap.region_b, points_of[a][nearest->first], q, d};
      }
      gaps.push_back(gap);
    }
  }
  std::sort(gaps.begin(), gaps.end(), [](const RegionGap& x, const RegionGap& y) { return x.distance < y.distance; });
  return gaps;
}

}  // namespace fg
