#pragma once
// Linear springs: the leaflet fibre segments and the chords (Section 2.1 of the paper).
// Each spring from point i to point j pulls with F_i = s (|X_j - X_i| - L0) (X_j - X_i)/|X_j - X_i|
// and stores 1/2 s (|X_j - X_i| - L0)^2 (see spring_kernel.hpp). The springs are kept as a
// structure of arrays and evaluated in one tight loop: this runs every time step.

#include "forces/force_model.hpp"
#include "network/network.hpp"

#include <span>
#include <string>
#include <vector>

namespace ib {

class SpringForces final : public ForceModel {
 public:
  SpringForces() = default;

  // Appends segments whose point indices are local to a structure whose points start at
  // `point_offset` in the global position array (several structures are concatenated).
  void append(std::span<const fg::Segment> segments, fg::Index point_offset = 0);

  std::size_t size() const { return s_.size(); }

  // Tension-only springs (mode "static", scene key static.tension_only): a compressed spring
  // exerts no force and adds no stiffness. A fibre path with no bending stiffness cannot
  // carry compression in equilibrium (it buckles at the point spacing: the tangent of a
  // compressed chain is indefinite), so the static solve seeks the relaxed, wrinkle-free
  // equilibrium of tension field theory. Off by default: the dynamics keep Eq. 6's springs.
  void set_tension_only(bool on) { tension_only_ = on; }
  bool tension_only() const { return tension_only_; }

  void add_forces(const Eigen::Matrix3Xd& X, double t, Eigen::Matrix3Xd& F) const override;
  double energy(const Eigen::Matrix3Xd& X, double t) const override;
  bool add_tangent(const Eigen::Matrix3Xd& X, double t,
                   std::vector<Eigen::Triplet<double>>& K) const override;
  std::string name() const override { return "springs"; }

 private:
  std::vector<fg::Index> i_, j_;   // global point indices of the two ends
  std::vector<double> s_, rest_;  // stiffness [N/m], rest length [m]
  bool tension_only_ = false;
};

}  // namespace ib
