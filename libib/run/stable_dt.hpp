#pragma once
// The time-step limit of the explicit IB scheme (docs/stability.md). The structure is
// advanced explicitly (the forces of Eq. 2 are evaluated at the predicted X^{n+1/2}), so
// the stiffest spring s sets the step: a fibre point carries about a grid cell of fluid,
// mass ~ rho h^3, and the step must resolve the period of that mass on the spring,
//     dt_s = C_s sqrt(rho h^3 / s),
// with C_s fitted per kernel, separately for segments (between two moving points; s the
// stiffest segment) and tethers (a point held at a fixed anchor; s the larger of the
// stiffest tether and the largest sum of tether stiffness in one grid cell, since tethered
// points closer than h move with the same fluid), from the stress test
// tests/libib/run/test_stability.cpp. Viscosity is Crank-Nicolson (implicit) and never
// limits the step; where the fluid damps a point within a step (dt >~ rho h^2 / mu) the
// point relaxes like dX/dt = -s X / (c mu h) and the limit becomes the larger
//     dt_v = C_v mu h / s,
// so each kind's limit is max(dt_s, dt_v) (viscosity only ever helps), and the estimate is
// the smaller of the segments' and the tethers' limits.

#include "integrators/ib_integrator.hpp"  // Predictor
#include "kernels/kernel_type.hpp"
#include "network/network.hpp"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace ib {

// The stiffest spring of one kind (segments or tethers) of a network or scene.
struct StiffSpring {
  std::string what;        // e.g. "segment 12 (points 40-41) of sphere.json" / "tether 3 (point 7) of ..."
  double stiffness = 0.0;  // [N/m]; 0: none of this kind
};

struct StiffestSprings {
  StiffSpring segment, tether;
  // Tethered points closer than h share the fluid of a grid cell and act on it as one
  // spring: the largest sum of tether stiffness over the tethered points in one cell of
  // the grid [N/m] (tether_cells), and how many points it sums. The tethers' limit uses
  // max(tether.stiffness, tether_cell) (measured: docs/stability.md, "Dense tethers").
  double tether_cell = 0.0;
  int tether_cell_count = 0;
  std::string tether_cell_what = {};  // e.g. "the 53 tethered points in grid cell (3, 40, 61) of housing.json"
};

// A tethered point in box coordinates and its tether's stiffness.
struct TetherSite {
  Eigen::Vector3d x;
  double stiffness = 0.0;  // [N/m]
  std::string source = {};  // the network's name
};

// The tethers of a network `name` placed by X' = R X + t.
void add_tether_sites(const fg::Network& net, const std::string& name, const Eigen::Matrix3d& R,
                      const Eigen::Vector3d& t, std::vector<TetherSite>& sites);

// Sets springs.tether_cell(_count) from the sites binned into the cells of the periodic
// box `box` [m] with n cells per direction.
void tether_cells(const std::vector<TetherSite>& sites, const Eigen::Vector3d& box, const std::array<int, 3>& n,
                  StiffestSprings& springs);

// A network as a scene places it, X' = R X + t (R = I, t = 0 for one placed already).
struct PlacedNetworkRef {
  const fg::Network* net;
  std::string name;  // names it in messages
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
};

// The stiffest springs of a scene's networks, tether cells binned on its grid.
StiffestSprings scene_springs(const std::vector<PlacedNetworkRef>& networks, const Eigen::Vector3d& box,
                              const std::array<int, 3>& n);

// The stiffer of the two kinds (a segment on a tie), for messages.
const StiffSpring& stiffest_spring(const StiffestSprings& springs);

// The stiffest segment and tether of `net`; `name` names the network in `what`.
StiffestSprings stiffest_springs(const fg::Network& net, const std::string& name);
// The stiffer of each kind of a and b (tether_cell: the larger).
StiffestSprings stiffer(const StiffestSprings& a, const StiffestSprings& b);

enum class SpringKind { segment, tether };

// The fitted constants (docs/stability.md, "Fitted constants").
double inertial_constant(KernelType kernel, SpringKind kind);  // C_s
double viscous_constant(KernelType kernel, SpringKind kind);   // C_v

struct StableDt {
  double dt = 0.0;         // the estimate [s]; +inf without springs
  StiffSpring limiting;    // the spring that sets it (or the densest tether cell)
  std::string label;       // "the stiffest segment", "the stiffest tether" or "the densest tethers"
  SpringKind kind = SpringKind::segment;
  double inertial = 0.0;   // its dt_s [s]
  double viscous = 0.0;    // its dt_v [s]
  std::string formula;     // how dt came about, with the numbers
};

// The estimate for density rho [kg/m^3], viscosity mu [Pa s], grid spacing h [m] (the
// smallest of the three), the kernel and the stiffest springs. The constants are fitted on
// the interpolating predictor; the extrapolating one's limit measured 0.30-0.65 of it
// (StabilityMap.ExtrapolatingPredictorRows), so its estimate is extrapolating_factor x that.
inline constexpr double extrapolating_factor = 0.29;
StableDt stable_dt(double rho, double mu, double h, KernelType kernel, const StiffestSprings& springs,
                   Predictor predictor = Predictor::interpolate);

}  // namespace ib
