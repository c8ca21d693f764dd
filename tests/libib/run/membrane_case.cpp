#include "membrane_case.hpp"

#include "forces/network_forces.hpp"
#include "forces/force_sum.hpp"
#include "forces/pressure_load.hpp"
#include "network/network_io.hpp"
#include "quad_net.hpp"
#include "scene/scene.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <fstream>
#include <numbers>

namespace ib::test {

namespace fs = std::filesystem;
using nlohmann::json;

fg::Network membrane_network(const MembraneSpec& spec) {
  const QuadMesh sphere = sphere_surface(spec.R, spec.n);
  QuadNet q = build_quad_net(sphere, spec.E, spec.h);
  for (auto& s : q.net.segments) s.rest_length *= spec.rest_factor;
  QuadMesh shape = sphere;
  shape.nodes = spec.stretch.asDiagonal() * sphere.nodes;
  q.net.points = q.points_of_nodes(shape.nodes);
  return q.net;
}

fs::path fresh_test_dir(const std::string& name) {
  const auto d = fs::path(IB_BINARY_DIR) / "test_runs" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

json membrane_scene(const fs::path& dir, const fg::Network& net, double box, int grid, double dt,
                    double end, double output_every) {
  fg::write_network(dir / "membrane.json", net);
  const double c = box / 2;
  json s = {
      {"description", "closed membrane at the box centre"},
      {"structures", json::array({{{"network", "membrane.json"}, {"translate", {c, c, c}}}})},
      {"fluid", {{"density", 1000.0}, {"viscosity", 0.01}, {"box", {box, box, box}},
                 {"grid", {grid, grid, grid}}, {"convection", false}}},
      {"time", {{"dt", dt}, {"end", end}, {"output_every", output_every}}},
      {"kernel", "ib4"},
      {"probes", json::array({{{"name", "p_in"}, {"type", "pressure"}, {"at", {c, c, c}}},
                              {{"name", "p_out"}, {"type", "pressure"}, {"at", {0.0, 0.0, 0.0}}}})}};
  write_scene(dir, s);
  return s;
}

fs::path write_scene(const fs::path& dir, const json& scene) {
  const auto file = dir / "scene.json";
  std::ofstream(file) << scene.dump(2) << '\n';
  return file;
}

RunSummary run_scene(const fs::path& dir, const json& scene) {
  RunOptions opt;
  opt.output_dir = results_dir(dir);
  opt.quiet = true;
  opt.fft_planning = FftPlanning::estimate;
  return run_simulation(read_scene(write_scene(dir, scene)), opt);
}

double enclosed_volume(const fg::Network& net, const Eigen::Matrix3Xd& X) {
  const Eigen::Vector3d o = X.rowwise().mean();
  double V = 0.0;
  for (const auto& el : net.elements) {
    const PressureElement e{el.points, el.recon};
    V += (X.col(el.points[4]) - o).dot(element_vector_area(X, e));
  }
  return std::abs(V) / 3.0;
}

// The centroid is evaluated once: left inside the expression, Eigen recomputes it for every
// point (O(N^2), 25 ms a frame at 4600 points).
double aspect_ratio(const Eigen::Matrix3Xd& X) {
  const Eigen::Vector3d o = X.rowwise().mean();
  const Eigen::Matrix3Xd Y = X.colwise() - o;
  const Eigen::Matrix3d M = Y * Y.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M);
  return std::sqrt(eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff());
}

double mean_radius(const Eigen::Matrix3Xd& X) {
  const Eigen::Vector3d o = X.rowwise().mean();
  return (X.colwise() - o).colwise().norm().mean();
}

double membrane_pressure_jump(const fg::Network& net, const Eigen::Matrix3Xd& X) {
  ForceSum forces;
  forces.add(make_springs(net));
  const Eigen::Matrix3Xd F = total_force(forces, X, 0.0);
  const Eigen::Vector3d o = X.rowwise().mean();
  double inward = 0.0;
  for (Eigen::Index k = 0; k < X.cols(); ++k) inward += F.col(k).dot((o - X.col(k)).normalized());
  const double R = mean_radius(X);
  return inward / (4.0 * std::numbers::pi * R * R);
}

}  // namespace ib::test
