#include "run/state_checkpoint.hpp"

#include <algorithm>

namespace ib {
namespace {

std::vector<double> pack(const VectorField& f) {
  std::vector<double> a;
  if (f.size() == 0) return a;
  a.reserve(std::size_t(3 * f.size()));
  for (int d = 0; d < 3; ++d) a.insert(a.end(), f[d].data(), f[d].data() + f[d].size());
  return a;
}

void unpack(const std::vector<double>& a, VectorField& f) {
  const auto n = std::size_t(f.size());
  for (int d = 0; d < 3; ++d)
    std::copy_n(a.begin() + std::ptrdiff_t(d * n), n, f[d].data());
}

}  // namespace

Checkpoint checkpoint_of(const IbState& state, std::string metadata) {
  Checkpoint c;
  c.step = state.step;
  c.time = state.t;
  c.metadata = std::move(metadata);
  c.arrays.emplace_back("X", std::vector<double>(state.X.data(), state.X.data() + state.X.size()));
  c.arrays.emplace_back("u", pack(state.u));
  c.arrays.emplace_back("convection_prev", pack(state.convection_prev));
  c.arrays.emplace_back("velocity_prev", std::vector<double>(state.velocity_prev.data(),
                                                             state.velocity_prev.data() + state.velocity_prev.size()));
  return c;
}

IbState state_of(const Checkpoint& c, const Grid& grid, Index num_points,
                 const std::filesystem::path& file) {
  IbState s;
  s.t = c.time;
  s.step = c.step;
  const auto& X = c.array("X", std::size_t(3 * num_points), file);
  s.X = Eigen::Map<const Eigen::Matrix3Xd>(X.data(), 3, num_points);
  s.u = VectorField(grid);
  unpack(c.array("u", std::size_t(3 * grid.size()), file), s.u);
  // The previous convective term is absent before the first step and in Stokes runs.
  const auto it = std::find_if(c.arrays.begin(), c.arrays.end(),
                               [](const auto& a) { return a.first == "convection_prev"; });
  if (it != c.arrays.end() && !it->second.empty()) {
    s.convection_prev = VectorField(grid);
    unpack(c.array("convection_prev", std::size_t(3 * grid.size()), file), s.convection_prev);
  }
  // The extrapolating predictor's U^{n-1/2} of the moving points (absent or empty otherwise;
  // the integrator ignores one of the wrong size and interpolates instead).
  const auto v = std::find_if(c.arrays.begin(), c.arrays.end(), [](const auto& a) { return a.first == "velocity_prev"; });
  if (v != c.arrays.end() && !v->second.empty() && v->second.size() % 3 == 0)
    s.velocity_prev = Eigen::Map<const Eigen::Matrix3Xd>(v->second.data(), 3, Index(v->second.size() / 3));
  return s;
}

}  // namespace ib
