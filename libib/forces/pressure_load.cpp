#include "forces/pressure_load.hpp"

#include "element/quad_reconstruction.hpp"
#include "forces/spring_kernel.hpp"

#include <cmath>
#include <numbers>
#include <utility>

namespace ib {

double PressureRamp::at(double t) const {
  const double s = t - start;
  if (s < 0.0) return 0.0;
  if (duration <= 0.0 || s >= duration) return value;
  const double tau = s / duration;
  switch (shape) {
    case RampShape::linear: return value * tau;
    case RampShape::smooth: return value * 0.5 * (1.0 - std::cos(std::numbers::pi * tau));
  }
  return value;
}

PressureLoad::PressureLoad(std::string region, std::vector<PressureElement> elements,
                           PressureRamp ramp, PressureSide side, PressureSplit split)
    : region_(std::move(region)),
      elements_(std::move(elements)),
      ramp_(ramp),
      sign_(side == PressureSide::along_normal ? 1.0 : -1.0),
      split_(split) {}

double PressureLoad::pressure(double t) const { return sign_ * ramp_.at(t); }

Eigen::Vector3d element_vector_area(const Eigen::Matrix3Xd& X, const PressureElement& e) {
  const auto& q = e.points;
  const fg::ElementPoints p{X.col(q[0]), X.col(q[1]), X.col(q[2]), X.col(q[3]), X.col(q[4])};
  return fg::quad_vector_area(fg::reconstruct_quad(p, e.recon));
}

void PressureLoad::add_forces(const Eigen::Matrix3Xd& X, double t, Eigen::Matrix3Xd& F) const {
  const double p = pressure(t);
  if (p == 0.0) return;
  for (const PressureElement& e : elements_) {
    const Eigen::Vector3d f = p * element_vector_area(X, e);
    if (split_ == PressureSplit::even) {
      const Eigen::Vector3d f5 = f / 5.0;
      for (const fg::Index k : e.points) F.col(k) += f5;
    } else {
      F.col(e.points[4]) += f;
    }
  }
}

namespace {

// [u]x, the matrix of the cross product: skew(u) v = u x v.
Eigen::Matrix3d skew(const Eigen::Vector3d& u) {
  Eigen::Matrix3d S;
  S << 0, -u.z(), u.y(), u.z(), 0, -u.x(), -u.y(), u.x(), 0;
  return S;
}

}  // namespace

bool PressureLoad::add_tangent(const Eigen::Matrix3Xd& X, double t,
                               std::vector<Eigen::Triplet<double>>& K) const {
  const double p = pressure(t);
  if (p == 0.0) return true;
  // A = 2 u x v with u = a3 - b1, v = b1 - a1 (see the header), so
  //   dA/da1 = -2 [u]x,  dA/da3 = -2 [v]x,  dA/db1 = 2 ([u]x + [v]x),  dA/db3 = dA/dc = 0.
  // K = -dF/dX, with F = w p A on each receiving point (w = 1/5, or 1 on the centre).
  const double w = split_ == PressureSplit::even ? 1.0 / 5.0 : 1.0;
  for (const PressureElement& e : elements_) {
    const fg::Index a1 = e.points[0], a3 = e.points[1], b1 = e.points[2];
    const Eigen::Vector3d u = X.col(a3) - X.col(b1), v = X.col(b1) - X.col(a1);
    const Eigen::Matrix3d Su = skew(u), Sv = skew(v);
    const double c = -w * p * 2.0;  // the factor of -dF/dX
    const std::array<std::pair<fg::Index, Eigen::Matrix3d>, 3> dA{
        {{a1, -c * Su}, {a3, -c * Sv}, {b1, c * (Su + Sv)}}};
    auto add_row = [&](fg::Index receiver) {
      for (const auto& [col, block] : dA) add_block(receiver, col, block, K);
    };
    if (split_ == PressureSplit::even) {
      for (const fg::Index r : e.points) add_row(r);
    } else {
      add_row(e.points[4]);
    }
  }
  return true;
}

}  // namespace ib
