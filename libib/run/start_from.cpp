#include "run/start_from.hpp"

#include "forces/point_hash.hpp"
#include "network/frame_io.hpp"
#include "network/input_error.hpp"
#include "network/network_io.hpp"
#include "network/run_structures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace ib {

std::vector<std::string> point_kinds(const fg::Network& net) {
  std::vector<std::string> kind(static_cast<std::size_t>(net.num_points()));
  for (const fg::Chord& c : net.chords)
    for (const fg::Index p : c.points) kind[static_cast<std::size_t>(p)] = "chord:" + c.name;
  for (const fg::Element& e : net.elements) {  // a chord's leaflet part belongs to the leaflet
    const std::string region = "region:" + net.regions.at(static_cast<std::size_t>(e.region)).name;
    for (const fg::Index p : e.points) kind[static_cast<std::size_t>(p)] = region;
  }
  return kind;
}

namespace {

// Wendland's C2 function of r = d / radius in [0, 1]: (1 - r)^4 (4 r + 1).
double wendland(double r) {
  const double a = 1.0 - r;
  return a * a * a * a * (4.0 * r + 1.0);
}

}  // namespace

Eigen::Matrix3Xd transfer_displacements(const Eigen::Matrix3Xd& from_X, const Eigen::Matrix3Xd& from_U,
                                        const std::vector<std::string>& from_kinds, const Eigen::Matrix3Xd& to_X,
                                        const std::vector<std::string>& to_kinds, double radius) {
  if (!(radius > 0.0)) throw std::invalid_argument("transfer_displacements: the radius must be > 0");
  std::map<std::string, std::vector<std::int64_t>> from_of_kind, to_of_kind;
  for (std::size_t p = 0; p < from_kinds.size(); ++p) from_of_kind[from_kinds[p]].push_back(std::int64_t(p));
  for (std::size_t q = 0; q < to_kinds.size(); ++q) to_of_kind[to_kinds[q]].push_back(std::int64_t(q));
  Eigen::Matrix3Xd U = Eigen::Matrix3Xd::Zero(3, to_X.cols());
  const double coincide2 = 1e-24 * radius * radius;
  PointHash hash;
  for (const auto& [kind, targets] : to_of_kind) {
    const auto found = from_of_kind.find(kind);
    if (found == from_of_kind.end())
      throw std::invalid_argument(fmt::format("no point of kind \"{}\" to take displacements from",
                                              kind.empty() ? "neither leaflet nor chord" : kind));
    const std::vector<std::int64_t>& sources = found->second;
    hash.build(from_X, sources, radius);
    for (const std::int64_t q : targets) {
      const Eigen::Vector3d x = to_X.col(q);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      double weight = 0.0;
      std::int64_t same = -1;
      hash.for_each_near(from_X, x, [&](std::size_t b) {
        const std::int64_t p = sources[b];
        const double d2 = (from_X.col(p) - x).squaredNorm();
        if (d2 <= coincide2) same = p;
        const double w = wendland(std::sqrt(d2) / radius);
        sum += w * from_U.col(p);
        weight += w;
      });
      if (same >= 0) {
        U.col(q) = from_U.col(same);
      } else if (weight > 0.0) {
        U.col(q) = sum / weight;
      } else {  // nothing within the radius: the nearest point of the kind
        std::int64_t nearest = sources.front();
        double best = std::numeric_limits<double>::infinity();
        for (const std::int64_t p : sources) {
          const double d2 = (from_X.col(p) - x).squaredNorm();
          if (d2 < best) best = d2, nearest = p;
        }
        U.col(q) = from_U.col(nearest);
      }
    }
  }
  return U;
}

Eigen::Matrix3Xd start_from_results(const std::filesystem::path& scene_file, const std::filesystem::path& results,
                                    const std::vector<const fg::Network*>& to, const Eigen::Matrix3Xd& to_X) {
  const std::string where =
      fmt::format("{}: static.start_from {}", scene_file.string(), results.lexically_normal().string());
  // Errors of the files it names get this run's context in front.
  auto in_context = [&](auto&& read) {
    try {
      return read();
    } catch (const fg::InputError& e) {
      throw fg::InputError(fmt::format("{}: {}", where, e.what()));
    }
  };
  const std::filesystem::path run_json = results / "run.json";
  if (!std::filesystem::is_regular_file(run_json))
    throw fg::InputError(fmt::format("{}: no run.json there (a results folder of ibsolve expected)", where));
  const fg::RunStructures run = in_context([&] { return fg::read_run_structures(run_json); });
  if (run.list.size() != to.size())
    throw fg::InputError(fmt::format("{}: its run.json lists {} structures, this scene has {} (they are matched in "
                                     "order)", where, run.list.size(), to.size()));
  const std::vector<fg::FrameInfo> frames = in_context([&] { return fg::list_frames(results); });
  if (frames.empty()) throw fg::InputError(fmt::format("{}: no frames (frames/frame_<step>.bin)", where));
  const fg::Frame last = in_context([&] { return fg::read_frame(frames.back().path); });
  if (last.points.cols() != run.total_points)
    throw fg::InputError(fmt::format("{}: {} holds {} points, run.json says {}", where, frames.back().path.string(),
                                     last.points.cols(), run.total_points));
  if (!last.points.allFinite())
    throw fg::InputError(fmt::format("{}: {} holds positions that are not finite (a run that blew up?)", where,
                                     frames.back().path.string()));
  Eigen::Matrix3Xd X = to_X;
  fg::Index offset = 0;
  for (std::size_t i = 0; i < to.size(); ++i) {
    const fg::RunStructure& s = run.list[i];
    const fg::Network earlier = in_context([&] { return fg::read_network(s.network); });
    if (earlier.num_points() != s.count)
      throw fg::InputError(fmt::format("{}: structures[{}]: run.json gives {} points, the network {} has {}", where, i,
                                       s.count, s.network.string(), earlier.num_points()));
    if (earlier.segments.empty())
      throw fg::InputError(fmt::format("{}: structures[{}]: the network {} has no segments", where, i, s.network.string()));
    double mean_rest = 0.0;
    for (const fg::Segment& g : earlier.segments) mean_rest += g.rest_length;
    mean_rest /= double(earlier.segments.size());
    const Eigen::Matrix3Xd from_X = (s.rotation * earlier.points).colwise() + s.translate;
    const Eigen::Matrix3Xd from_U = last.points.middleCols(s.first, s.count) - from_X;
    const fg::Index n = to[i]->num_points();
    try {
      X.middleCols(offset, n) += transfer_displacements(from_X, from_U, point_kinds(earlier), to_X.middleCols(offset, n),
                                                        point_kinds(*to[i]), mean_rest);
    } catch (const std::invalid_argument& e) {
      throw fg::InputError(fmt::format("{}: structures[{}] (the earlier {}): {}", where, i, s.network.string(), e.what()));
    }
    offset += n;
  }
  return X;
}

}  // namespace ib
