#pragma once
// Bending beams along the fibre lines (beyond the paper, which names the missing bending
// stiffness as its model's main weakness: leaflets crimp on closure and open late, Sections
// 3.2.2 and 4). Each beam is a three-point stencil i-k-j with a frame point p; its energy,
// force and frame are in beam_kernel.hpp. fibregen writes the beams of the regions whose
// config asks for bending (docs/fibregen.md, "bending").

#include "forces/force_model.hpp"
#include "network/network.hpp"

#include <array>
#include <span>
#include <string>
#include <vector>

namespace ib {

class BeamForces final : public ForceModel {
 public:
  BeamForces() = default;

  // Appends beams whose point indices are local to a structure starting at `point_offset`.
  void append(std::span<const fg::Beam> beams, fg::Index point_offset = 0);

  std::size_t size() const { return kb_.size(); }
  double stiffness(std::size_t b) const { return kb_[b]; }
  // The beam's four global point indices (i, k, j, frame).
  const std::array<fg::Index, 4>& points(std::size_t b) const { return points_[b]; }

  void add_forces(const Eigen::Matrix3Xd& X, double t, Eigen::Matrix3Xd& F) const override;
  double energy(const Eigen::Matrix3Xd& X, double t) const override;
  // Straight beams (rest curvature 0) have the exact constant tangent k_b (s s^T) x I,
  // s = (1, -2, 1). A curved beam's 12 x 12 tangent is taken by central differences of its
  // analytic gradient (relative error ~1e-8 at the step used): the exact Hessian of the
  // rotating frame is long, and only the static solver asks for it.
  bool add_tangent(const Eigen::Matrix3Xd& X, double t,
                   std::vector<Eigen::Triplet<double>>& K) const override;
  std::string name() const override { return "beams"; }

 private:
  std::vector<std::array<fg::Index, 4>> points_;  // i, k, j, frame (global)
  std::vector<double> kb_;                        // [N/m]
  std::vector<Eigen::Vector3d> rest_;             // (c_t, c_w, c_n) [m]
};

}  // namespace ib
