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
}

std::vector<std::pair<fg::Index, fg::Index>> ContactPenalty::pairs(const Eigen::Matrix3Xd& X) const {
  PointHash hash;
  hash.build(X, points_, params_.distance);
  std::vector<std::pair<fg::Index, fg::Index>> out;
  hash.for_each_pair(X, [&](std::size_t a, std::size_t b) {
    if (partners_[static_cast<std::size_t>(group_[a] * groups_ + group_[b])])
      out.emplace_back(points_[a], points_[b]);
  });
  return out;
}

void ContactPenalty::add_forces(const Eigen::Matrix3Xd& X, double /*t*/, Eigen::Matrix3Xd& F) const {
  for (const auto& [p, q] : pairs(X)) {
    const Eigen::Vector3d f = spring_force(X.col(q) - X.col(p), params_.stiffness, params_.distance);
    F.col(p) += f;
    F.col(q) -= f;
  }
}

double ContactPenalty::energy(const Eigen::Matrix3Xd& X, double /*t*/) const {
  double e = 0.0;
  for (const auto& [p, q] : pairs(X))
    e += spring_energy(X.col(q) - X.col(p), params_.stiffness, params_.distance);
  return e;
}

bool ContactPenalty::add_tangent(const Eigen::Matrix3Xd& X, double /*t*/,
                                 std::vector<Eigen::Triplet<double>>& K) const {
  for (const auto& [p, q] : pairs(X))
    add_pair_tangent(p, q, spring_stiffness(X.col(q) - X.col(p), params_.stiffness, params_.distance), K);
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
