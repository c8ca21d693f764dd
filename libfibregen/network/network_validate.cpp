// validate_network: the invariants of a version-1 network (docs/network-format.md,
// "Validation"). The file reader checks types and shapes while parsing and then calls this
// for everything that concerns values, so a file and a network built in memory get the same
// messages, each naming the JSON path of the offending value.
#include "network/input_error.hpp"
#include "network/network_io.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace fg {
namespace {

class Checker {
 public:
  explicit Checker(const std::string& where) : where_(where) {}

  [[noreturn]] void fail(std::string_view path, std::string_view what) const {
    if (where_.empty()) throw InputError(fmt::format("{}: {}", path, what));
    throw InputError(fmt::format("{}: {}: {}", where_, path, what));
  }

  // The path is built only on failure: these run once per number of a million-point network.
  template <class PathFn>
  void finite(double x, std::string_view what, PathFn&& path) const {
    if (!std::isfinite(x)) fail(path(), fmt::format("{} must be finite, got {}", what, x));
  }
  template <class PathFn>
  void positive(double x, std::string_view what, PathFn&& path) const {
    finite(x, what, path);
    if (!(x > 0)) fail(path(), fmt::format("{} must be > 0, got {}", what, x));
  }
  template <class PathFn>
  void index(Index k, std::size_t n, std::string_view what, PathFn&& path) const {
    if (k < 0 || static_cast<std::size_t>(k) >= n)
      fail(path(), fmt::format("{} index must be in [0, {}), got {}", what, n, k));
  }

 private:
  const std::string& where_;
};

void check_source(const Checker& c, const Source& s) {
  if (s.config.empty()) return;
  const auto config = nlohmann::json::parse(s.config, nullptr, /*allow_exceptions=*/false);
  if (!config.is_object())
    c.fail("source.config", "must be a JSON object (or empty for none)");
}

void check_materials(const Checker& c, const Network& net) {
  for (std::size_t k = 0; k < net.materials.size(); ++k) {
    const Material& m = net.materials[k];
    c.positive(m.E, "Young's modulus E", [&] { return fmt::format("materials[{}].E", k); });
    c.positive(m.thickness, "thickness",
               [&] { return fmt::format("materials[{}].thickness", k); });
  }
  for (std::size_t k = 0; k < net.regions.size(); ++k)
    c.index(net.regions[k].material, net.materials.size(), "material",
            [&] { return fmt::format("regions[{}].material", k); });
}

void check_points(const Checker& c, const Network& net) {
  const double* x = net.points.data();
  for (Eigen::Index n = 0; n < net.points.size(); ++n)
    c.finite(x[n], "coordinate", [&] { return fmt::format("points[{}][{}]", n / 3, n % 3); });
}

void check_segments(const Checker& c, const Network& net) {
  const auto num_points = static_cast<std::size_t>(net.num_points());
  for (std::size_t k = 0; k < net.segments.size(); ++k) {
    const Segment& s = net.segments[k];
    c.index(s.i, num_points, "point", [&] { return fmt::format("segments[{}][0]", k); });
    c.index(s.j, num_points, "point", [&] { return fmt::format("segments[{}][1]", k); });
    if (s.i == s.j)
      c.fail(fmt::format("segments[{}]", k),
             fmt::format("a segment must join two different points, got {} twice", s.i));
    c.positive(s.stiffness, "stiffness", [&] { return fmt::format("segments[{}][2]", k); });
    c.positive(s.rest_length, "rest length", [&] { return fmt::format("segments[{}][3]", k); });
  }
}

void check_elements(const Checker& c, const Network& net) {
  const auto num_points = static_cast<std::size_t>(net.num_points());
  for (std::size_t k = 0; k < net.elements.size(); ++k) {
    const Element& e = net.elements[k];
    c.index(e.region, net.regions.size(), "region",
            [&] { return fmt::format("elements[{}].region", k); });
    for (std::size_t m = 0; m < e.points.size(); ++m)
      c.index(e.points[m], num_points, "point",
              [&] { return fmt::format("elements[{}].points[{}]", k, m); });
    auto sorted = e.points;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      c.fail(fmt::format("elements[{}].points", k),
             fmt::format("the 5 points [a1, a3, b1, b3, c] must be distinct, got {}", e.points));
    c.positive(e.area, "area", [&] { return fmt::format("elements[{}].area", k); });
    for (int m = 0; m < 3; ++m)
      c.finite(e.recon[m], "reconstruction coefficient",
               [&] { return fmt::format("elements[{}].recon[{}]", k, m); });
  }
}

void check_chords(const Checker& c, const Network& net) {
  const auto num_points = static_cast<std::size_t>(net.num_points());
  for (std::size_t k = 0; k < net.chords.size(); ++k) {
    const Chord& ch = net.chords[k];
    c.positive(ch.E, "Young's modulus E", [&] { return fmt::format("chords[{}].E", k); });
    c.positive(ch.area, "cross-section area", [&] { return fmt::format("chords[{}].area", k); });
    for (std::size_t m = 0; m < ch.points.size(); ++m)
      c.index(ch.points[m], num_points, "point",
              [&] { return fmt::format("chords[{}].points[{}]", k, m); });
    for (std::size_t m = 0; m < ch.segments.size(); ++m)
      c.index(ch.segments[m], net.segments.size(), "segment",
              [&] { return fmt::format("chords[{}].segments[{}]", k, m); });
  }
}

void check_tethers(const Checker& c, const Network& net) {
  const auto num_points = static_cast<std::size_t>(net.num_points());
  for (std::size_t k = 0; k < net.tethers.size(); ++k) {
    const Tether& t = net.tethers[k];
    c.index(t.point, num_points, "point", [&] { return fmt::format("tethers[{}][0]", k); });
    for (int m = 0; m < 3; ++m)
      c.finite(t.anchor[m], "anchor coordinate",
               [&] { return fmt::format("tethers[{}][{}]", k, m + 1); });
    c.positive(t.stiffness, "stiffness", [&] { return fmt::format("tethers[{}][4]", k); });
  }
}

// The bending beams of issue 8 (network.hpp): W = stiffness/2 |X_i - 2 X_k + X_j - C|^2 needs
// four distinct points (k in the middle, frame off the line) and a positive stiffness; the
// rest curvature C may be anything finite (zero: straight at rest; negative: curved the other way).
void check_beams(const Checker& c, const Network& net) {
  const auto num_points = static_cast<std::size_t>(net.num_points());
  for (std::size_t k = 0; k < net.beams.size(); ++k) {
    const Beam& b = net.beams[k];
    const std::array<Index, 4> points{b.i, b.k, b.j, b.frame};
    for (std::size_t m = 0; m < points.size(); ++m)
      c.index(points[m], num_points, "point", [&] { return fmt::format("beams[{}][{}]", k, m); });
    auto sorted = points;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      c.fail(fmt::format("beams[{}]", k),
             fmt::format("the 4 points [i, k, j, frame] must be distinct, got {}", points));
    c.positive(b.stiffness, "stiffness", [&] { return fmt::format("beams[{}][4]", k); });
    for (int m = 0; m < 3; ++m)
      c.finite(b.rest_curvature[m], "rest curvature component",
               [&] { return fmt::format("beams[{}][{}]", k, m + 5); });
  }
}

}  // namespace

void validate_network(const Network& network, const std::string& where) {
  const Checker c(where);
  check_source(c, network.source);
  check_materials(c, network);
  check_points(c, network);
  check_segments(c, network);
  check_elements(c, network);
  check_chords(c, network);
  check_tethers(c, network);
  check_beams(c, network);
}

}  // namespace fg
