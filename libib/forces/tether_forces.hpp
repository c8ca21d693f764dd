#pragma once
// Tethering springs (Section 2.1 of the paper): a stiff single-segment fibre from a point to
// a fixed anchor, with zero rest length, so F = -k (X - anchor) and energy 1/2 k |X - anchor|^2.
// They hold the annulus and the papillary points (the boundary conditions).

#include "forces/force_model.hpp"
#include "network/network.hpp"

#include <span>
#include <string>
#include <vector>

namespace ib {

class TetherForces final : public ForceModel {
 public:
  TetherForces() = default;

  // Appends tethers of a structure whose points start at `point_offset` and whose points
  // and anchors are translated by `translate` [m] (the scene's placement of a network).
  void append(std::span<const fg::Tether> tethers, fg::Index point_offset = 0,
              const Eigen::Vector3d& translate = Eigen::Vector3d::Zero());

  std::size_t size() const { return k_.size(); }
  fg::Index point(std::size_t k) const { return point_[k]; }
  Eigen::Vector3d anchor(std::size_t k) const { return anchor_.col(static_cast<Eigen::Index>(k)); }

  void add_forces(const Eigen::Matrix3Xd& X, double t, Eigen::Matrix3Xd& F) const override;
  double energy(const Eigen::Matrix3Xd& X, double t) const override;
  bool add_tangent(const Eigen::Matrix3Xd& X, double t,
                   std::vector<Eigen::Triplet<double>>& K) const override;
  std::string name() const override { return "tethers"; }

 private:
  std::vector<fg::Index> point_;
  Eigen::Matrix3Xd anchor_;  // 3 x #tethers [m]
  std::vector<double> k_;    // stiffness [N/m]
};

}  // namespace ib
