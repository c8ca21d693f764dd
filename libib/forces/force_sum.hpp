#pragma once
// The sum of the force models a scene asks for: itself a ForceModel, so that the dynamic
// integrators and the static solver see one force. Models that a scene does not use are
// never added, so they cost nothing.

#include "forces/force_model.hpp"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace ib {

class ForceSum final : public ForceModel {
 public:
  ForceSum() = default;

  // Takes ownership; a null model is ignored (the builders return null for empty sets).
  void add(std::unique_ptr<ForceModel> model);

  std::span<const std::unique_ptr<ForceModel>> models() const { return models_; }
  bool empty() const { return models_.empty(); }

  void add_forces(const Eigen::Matrix3Xd& X, double t, Eigen::Matrix3Xd& F) const override;
  double energy(const Eigen::Matrix3Xd& X, double t) const override;
  // True if every model has an analytic tangent (all are still asked to add theirs).
  bool add_tangent(const Eigen::Matrix3Xd& X, double t,
                   std::vector<Eigen::Triplet<double>>& K) const override;
  std::string name() const override;  // "springs+tethers+pressure:leaflet"

 private:
  std::vector<std::unique_ptr<ForceModel>> models_;
};

// The total force at (X, t): a fresh 3 x #points array.
Eigen::Matrix3Xd total_force(const ForceModel& model, const Eigen::Matrix3Xd& X, double t);

// The tangent K = -dF/dX as a compressed sparse matrix (3N x 3N). Returns false (and
// leaves K empty) if the model has no analytic tangent.
bool tangent_matrix(const ForceModel& model, const Eigen::Matrix3Xd& X, double t,
                    Eigen::SparseMatrix<double>& K);

}  // namespace ib
