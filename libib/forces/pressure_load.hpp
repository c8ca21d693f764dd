#pragma once
// Follower pressure on the elements of a region (Section 2.3 of the paper): each element's
// quad is rebuilt from its CURRENT fibre points (Eqs. 7-8) and gets the force
//   f_E = p(t) A_E n_E   (A_E n_E = the rebuilt quad's vector area),
// shared evenly by its five fibre points (the paper's way, the default) or put on its
// centre point only (which removes the local bulge of edge midpoints whose fibre family is
// slack, with the same continuum limit; docs/validation.md compares the two).
// p(t) is 0 until a start time, then rises to its final value over a ramp time, linearly or
// smoothly (a closing pressure that acts late in a flow cycle starts late).
//
// The load is non-conservative in general (energy() returns 0); its tangent is exact and
// non-symmetric. Because N3 - N1 = 2 (a3 - b1) and N4 - N2 = 2 (b1 - a1) by Eq. 8, the vector
// area of the rebuilt quad is A = 2 (a3 - b1) x (b1 - a1): the gamma term of Eq. 7 (and
// alpha, beta and c) cancel from it, and it is bilinear in a1, a3, b1.

#include "forces/force_model.hpp"
#include "network/network.hpp"

#include <array>
#include <string>
#include <vector>

namespace ib {

enum class RampShape { linear, smooth };      // smooth: (1 - cos(pi t/T))/2
enum class PressureSplit { even, centre };    // five points evenly, or the centre point only
enum class PressureSide { along_normal, against_normal };  // relative to n_E of the node order

struct PressureRamp {
  double value = 0.0;     // final pressure [Pa]
  double duration = 0.0;  // ramp time T [s]; 0 = the full value from t = 0
  RampShape shape = RampShape::linear;
  double start = 0.0;     // p = 0 before this time [s]; the ramp runs from it

  double at(double t) const;  // p(t) [Pa]
  double full_at() const { return start + duration; }  // when p reaches its value [s]
};

// One element as the load sees it: global indices {a1, a3, b1, b3, c} and (alpha, beta, gamma).
struct PressureElement {
  std::array<fg::Index, 5> points{};
  Eigen::Vector3d recon = Eigen::Vector3d::Zero();
};

class PressureLoad final : public ForceModel {
 public:
  PressureLoad(std::string region, std::vector<PressureElement> elements, PressureRamp ramp,
               PressureSide side = PressureSide::along_normal,
               PressureSplit split = PressureSplit::even);

  // The signed pressure acting along n_E at time t [Pa].
  double pressure(double t) const;
  std::size_t size() const { return elements_.size(); }
  const PressureRamp& ramp() const { return ramp_; }

  void add_forces(const Eigen::Matrix3Xd& X, double t, Eigen::Matrix3Xd& F) const override;
  double energy(const Eigen::Matrix3Xd& /*X*/, double /*t*/) const override { return 0.0; }
  bool add_tangent(const Eigen::Matrix3Xd& X, double t,
                   std::vector<Eigen::Triplet<double>>& K) const override;
  std::string name() const override { return "pressure:" + region_; }

 private:
  std::string region_;
  std::vector<PressureElement> elements_;
  PressureRamp ramp_;
  double sign_;
  PressureSplit split_;
};

// The rebuilt quad's vector area A_E n_E from the current positions (Eqs. 7-8).
Eigen::Vector3d element_vector_area(const Eigen::Matrix3Xd& X, const PressureElement& e);

}  // namespace ib
