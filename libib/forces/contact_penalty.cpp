#include "forces/contact_penalty.hpp"

#include "forces/spring_kernel.hpp"
#include "network/input_error.hpp"

#include <fmt/format.h>

#include <cmath>
#include <utility>

namespace ib {

ContactPenalty::ContactPenalty(std::vector<fg::Index> points, std::vector<int> group,
                               std::vector<char> partners, ContactParams params)
    : points_(std::move(points)),
      group_(std::move(group)),
      partners_(std::move(partners)),
      groups_(static_cast<int>(std::lround(std::sqrt(static_cast<double>(partners_.size()))))),
      params_(params) {
  if (group_.size() != points_.size())
    throw fg::InputError(fmt::format("contact: {} group ids for {} points", group_.size(),
                                     points_.size()));
  if (static_cast<std::size_t>(groups_) * static_cast<std::size_t>(groups_) != partners_.size())
    throw fg::InputError(fmt::format("contact: partner table of {} entries is not square",
                                     partners_.size()));
  for (const int g : group_)
    if (g < 0 || g >= groups_)
      throw fg::InputError(fmt::format("contact: group {} outside 0..{}", g, groups_ - 1));
  if (!(params_.distance > 0.0) || !(params_.stiffness > 0.0))
    throw fg::InputError(fmt::format("contact: distance {} m and stiffness {} N/m must be > 0",
                                     params_.distance, params_.stiffness));
  group_points_.resize(static_cast<std::size_t>(groups_));
  for (std::size_t k = 0; k < points_.size(); ++k)
    group_points_[static_cast<std::size_t>(group_[k])].push_back(points_[k]);
}

std::vector<std::pair<fg::Index, fg::Index>> ContactPenalty::pairs(const Eigen::Matrix3Xd& X) const {
  std::vector<PointHash> hashes(static_cast<std::size_t>(groups_));
  for (int g = 0; g < groups_; ++g) {
    const bool queried = [&] {
      for (int o = 0; o < groups_; ++o)
        if (partners(g, o)) return true;
      return false;
    }();
    if (queried) hashes[static_cast<std::size_t>(g)].build(X, group_points_[static_cast<std::size_t>(g)], params_.distance);
  }
  std::vector<std::pair<fg::Index, fg::Index>> out;
  for (int g1 = 0; g1 < groups_; ++g1)
    for (int g2 = g1; g2 < groups_; ++g2) {
      if (!partners(g1, g2)) continue;
      const auto& p1 = group_points_[static_cast<std::size_t>(g1)];
      const auto& p2 = group_points_[static_cast<std::size_t>(g2)];
      const PointHash& hash2 = hashes[static_cast<std::size_t>(g2)];
      if (g1 == g2) {  // a group in contact with itself
        hash2.for_each_pair(X, [&](std::size_t a, std::size_t b) { out.emplace_back(p2[a], p2[b]); });
        continue;
      }
      for (const fg::Index p : p1)
        hash2.for_each_near(X, X.col(p), [&](std::size_t b) { out.emplace_back(p, p2[b]); });
    }
  return out;
}

namespace {

// The smooth law on the pair (p, q), v = X_q - X_p, r = |v| < d: the force on p is h(r) v/r
// with h = -k (d - r)^2 / d (repulsive), and dF_p/dX_q = h' e e^T + (h / r)(I - e e^T),
// h' = 2 k (d - r) / d, e = v / r (the spring kernel's block for a general central force).
Eigen::Vector3d smooth_force(const Eigen::Vector3d& v, double k, double d) {
  const double r = v.norm();
  if (r == 0.0 || r >= d) return Eigen::Vector3d::Zero();
  return (-k * (d - r) * (d - r) / (d * r)) * v;
}

Eigen::Matrix3d smooth_stiffness(const Eigen::Vector3d& v, double k, double d) {
  const double r = v.norm();
  if (r == 0.0 || r >= d) return Eigen::Matrix3d::Zero();
  const Eigen::Vector3d e = v / r;
  const double h = -k * (d - r) * (d - r) / d, dh = 2.0 * k * (d - r) / d;
  const Eigen::Matrix3d ee = e * e.transpose();
  return dh * ee + (h / r) * (Eigen::Matrix3d::Identity() - ee);
}

}  // namespace

void ContactPenalty::add_forces(const Eigen::Matrix3Xd& X, double /*t*/, Eigen::Matrix3Xd& F) const {
  const bool smooth = params_.law == ContactLaw::smooth;
  for (const auto& [p, q] : pairs(X)) {
    const Eigen::Vector3d v = X.col(q) - X.col(p);
    const Eigen::Vector3d f = smooth ? smooth_force(v, params_.stiffness, params_.distance)
                                     : spring_force(v, params_.stiffness, params_.distance);
    F.col(p) += f;
    F.col(q) -= f;
  }
}

double ContactPenalty::energy(const Eigen::Matrix3Xd& X, double /*t*/) const {
  double e = 0.0;
  const double d = params_.distance;
  for (const auto& [p, q] : pairs(X)) {
    const Eigen::Vector3d v = X.col(q) - X.col(p);
    if (params_.law == ContactLaw::smooth) {
      const double r = v.norm();
      if (r < d) e += params_.stiffness * (d - r) * (d - r) * (d - r) / (3.0 * d);
    } else {
      e += spring_energy(v, params_.stiffness, d);
    }
  }
  return e;
}

bool ContactPenalty::add_tangent(const Eigen::Matrix3Xd& X, double /*t*/,
                                 std::vector<Eigen::Triplet<double>>& K) const {
  const bool smooth = params_.law == ContactLaw::smooth;
  for (const auto& [p, q] : pairs(X)) {
    const Eigen::Vector3d v = X.col(q) - X.col(p);
    add_pair_tangent(p, q, smooth ? smooth_stiffness(v, params_.stiffness, params_.distance)
                                  : spring_stiffness(v, params_.stiffness, params_.distance), K);
  }
  return true;
}

std::unique_ptr<ContactPenalty> make_region_contact(const fg::Network& net, fg::Index point_offset,
                                                    ContactParams params) {
  const auto G = static_cast<int>(net.regions.size());
  std::vector<int> region_of(static_cast<std::size_t>(net.num_points()), -1);
  // touches[r * G + s]: regions r and s hold a common point.
  std::vector<char> touches(static_cast<std::size_t>(G * G), 0);
  for (const fg::Element& e : net.elements) {
    const int r = static_cast<int>(e.region);
    for (const fg::Index k : e.points) {
      int& owner = region_of[static_cast<std::size_t>(k)];
      if (owner < 0) owner = r;
      touches[static_cast<std::size_t>(owner * G + r)] = touches[static_cast<std::size_t>(r * G + owner)] = 1;
    }
  }
  std::vector<char> partners(touches.size(), 0);
  bool any = false;
  for (int r = 0; r < G; ++r)
    for (int s = 0; s < G; ++s)
      if (r != s && !touches[static_cast<std::size_t>(r * G + s)]) {
        partners[static_cast<std::size_t>(r * G + s)] = 1;
        any = true;
      }
  if (!any) return nullptr;
  std::vector<fg::Index> points;
  std::vector<int> group;
  for (std::size_t k = 0; k < region_of.size(); ++k)
    if (region_of[k] >= 0) {
      points.push_back(static_cast<fg::Index>(k) + point_offset);
      group.push_back(region_of[k]);
    }
  return std::make_unique<ContactPenalty>(std::move(points), std::move(group), std::move(partners),
                                          params);
}

}  // namespace ib
