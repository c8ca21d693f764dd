#pragma once
// Test helper for the whole-pipeline cases: closed membranes (a cubed sphere turned into an
// Eq. 6 fibre network, optionally stretched into an ellipsoid) written as network files
// with a scene next to them, and the measurements the tests make on the frames.

#include "network/network.hpp"
#include "run/run_simulation.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <filesystem>

namespace ib::test {

struct MembraneSpec {
  double R = 0.008;           // radius of the sphere [m]
  int n = 12;                 // quads per cube-face edge
  double E = 1.0e3;           // [Pa]
  double h = 1.0e-4;          // thickness [m]
  double rest_factor = 0.9;   // rest lengths = rest_factor x the sphere's lengths (prestress)
  // Semi-axes of the initial shape divided by R (1, 1, 1: the sphere itself). The rest
  // lengths stay the sphere's, so the equilibrium is a sphere.
  Eigen::Vector3d stretch = Eigen::Vector3d::Ones();
};

// The network centred at the origin.
fg::Network membrane_network(const MembraneSpec& spec);

// A fresh folder under the build tree for one test.
std::filesystem::path fresh_test_dir(const std::string& name);

// Writes DIR/membrane.json and DIR/scene.json (a dynamic scene on a periodic cube of side
// `box` with `grid` cells, the membrane at the box centre, probes p_in at the centre and
// p_out at the corner, Stokes flow). Returns the scene's JSON so a test can change it and
// write it again with write_scene.
nlohmann::json membrane_scene(const std::filesystem::path& dir, const fg::Network& net,
                              double box, int grid, double dt, double end, double output_every);
std::filesystem::path write_scene(const std::filesystem::path& dir, const nlohmann::json& scene);

// Writes `scene` as DIR/scene.json and runs it through run_simulation, quietly, with FFTW
// "estimate" plans, into DIR/results (results_dir(dir)).
RunSummary run_scene(const std::filesystem::path& dir, const nlohmann::json& scene);
inline std::filesystem::path results_dir(const std::filesystem::path& dir) { return dir / "results"; }

// Enclosed volume from the fibre points: V = 1/3 sum_E (c_E - o) . A_E n_E with c_E the
// element centre point, A_E n_E the vector area of the quad rebuilt by Eqs. 7-8 and o the
// centroid of the points. Second-order accurate for a smooth closed surface.
double enclosed_volume(const fg::Network& net, const Eigen::Matrix3Xd& X);

// sqrt(largest / smallest eigenvalue) of the points' second-moment tensor: the ratio of
// the longest to the shortest semi-axis for an ellipsoid sampled evenly, 1 for a sphere.
double aspect_ratio(const Eigen::Matrix3Xd& X);

// Mean of |X_k - centroid|.
double mean_radius(const Eigen::Matrix3Xd& X);

// The pressure jump the membrane's spring forces balance: sum_k F_k . n_k / (4 pi R^2),
// n_k the inward unit vector (centroid - X_k) / |.|, R the mean radius. For a uniform
// isotropic tension T this is the Laplace jump 2T/R.
double membrane_pressure_jump(const fg::Network& net, const Eigen::Matrix3Xd& X);

}  // namespace ib::test
