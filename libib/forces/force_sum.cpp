#include "forces/force_sum.hpp"

namespace ib {

void ForceSum::add(std::unique_ptr<ForceModel> model) {
  if (model) models_.push_back(std::move(model));
}

void ForceSum::add_forces(const Eigen::Matrix3Xd& X, double t, Eigen::Matrix3Xd& F) const {
  for (const auto& m : models_) m->add_forces(X, t, F);
}

double ForceSum::energy(const Eigen::Matrix3Xd& X, double t) const {
  double e = 0.0;
  for (const auto& m : models_) e += m->energy(X, t);
  return e;
}

bool ForceSum::add_tangent(const Eigen::Matrix3Xd& X, double t,
                           std::vector<Eigen::Triplet<double>>& K) const {
  bool all = true;
  for (const auto& m : models_) all = m->add_tangent(X, t, K) && all;
  return all;
}

std::string ForceSum::name() const {
  std::string n;
  for (const auto& m : models_) {
    if (!n.empty()) n += '+';
    n += m->name();
  }
  return n.empty() ? "none" : n;
}

Eigen::Matrix3Xd total_force(const ForceModel& model, const Eigen::Matrix3Xd& X, double t) {
  Eigen::Matrix3Xd F = Eigen::Matrix3Xd::Zero(3, X.cols());
  model.add_forces(X, t, F);
  return F;
}

bool tangent_matrix(const ForceModel& model, const Eigen::Matrix3Xd& X, double t,
                    Eigen::SparseMatrix<double>& K) {
  std::vector<Eigen::Triplet<double>> triplets;
  const Eigen::Index n = 3 * X.cols();
  K.resize(n, n);
  if (!model.add_tangent(X, t, triplets)) {
    K.setZero();
    return false;
  }
  K.setFromTriplets(triplets.begin(), triplets.end());  // duplicates are summed
  return true;
}

}  // namespace ib
