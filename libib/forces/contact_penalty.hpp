#pragma once
// Penalty contact between surfaces that share no point (leaflets that coapt under back
// pressure must not pass through each other). Points of two partner groups closer than the
// contact distance d repel like a compressed spring of rest length d:
//   F_p = k (r - d) (X_q - X_p)/r for r = |X_q - X_p| < d,   energy 1/2 k (d - r)^2,
// i.e. the spring law of spring_kernel.hpp, active only in compression. The force is
// continuous at r = d; the tangent jumps there (Newton's line search copes).
//
// The "smooth" law (ContactLaw::smooth) repels with k (d - r)^2 / d instead, energy
// k (d - r)^3 / (3 d): the same stiffness scale (k at r = d/2, 2k at r = 0), but force AND
// tangent vanish at r = d, so a pair entering or leaving contact changes the tangent
// continuously. With hundreds of coapting pairs near r = d (a closed valve) the linear law's
// tangent jump makes Newton chatter between pair sets; the static valves converge with the
// smooth law (docs/validation.md, "Static valves at 16 kPa").
//
// Point-to-point contact holds surfaces apart only if d is at least about the spacing of
// their fibre points (otherwise a point can slip between two of the other surface): choose
// d >= ~1.5 x the point spacing. Pairs are found with a uniform-grid hash of cell d, one per
// group, queried only by the points of its partner groups: a search over all points together
// spent most of its time on the ~20 neighbours each point has in its own leaflet (10 % of the
// static mitral solve; docs/benchmarks.md, "Static solver").

#include "forces/force_model.hpp"
#include "forces/point_hash.hpp"
#include "network/network.hpp"

#include <memory>
#include <string>
#include <vector>

namespace ib {

enum class ContactLaw { linear, smooth };  // k (d - r), or k (d - r)^2 / d (above)

struct ContactParams {
  double distance = 0.0;   // contact distance d [m]
  double stiffness = 0.0;  // penalty k [N/m]
  ContactLaw law = ContactLaw::linear;
};

class ContactPenalty final : public ForceModel {
 public:
  // points: global indices taking part; group[k] the group of points[k] (0 .. G-1);
  // partners: G x G, row-major, nonzero where two groups are in contact with each other.
  ContactPenalty(std::vector<fg::Index> points, std::vector<int> group,
                 std::vector<char> partners, ContactParams params);

  // The pairs (global indices) currently in contact.
  std::vector<std::pair<fg::Index, fg::Index>> pairs(const Eigen::Matrix3Xd& X) const;

  void add_forces(const Eigen::Matrix3Xd& X, double t, Eigen::Matrix3Xd& F) const override;
  double energy(const Eigen::Matrix3Xd& X, double t) const override;
  bool add_tangent(const Eigen::Matrix3Xd& X, double t,
                   std::vector<Eigen::Triplet<double>>& K) const override;
  std::string name() const override { return "contact"; }

 private:
  bool partners(int g1, int g2) const {
    return partners_[static_cast<std::size_t>(g1 * groups_ + g2)] || partners_[static_cast<std::size_t>(g2 * groups_ + g1)];
  }

  std::vector<fg::Index> points_;
  std::vector<int> group_;
  std::vector<char> partners_;
  int groups_;
  ContactParams params_;
  std::vector<std::vector<fg::Index>> group_points_;  // the points of each group
};

// Contact between the regions of one network (placed at point_offset) that share no point:
// each point takes the region of the first element that holds it. Returns null when no two
// regions are partners.
std::unique_ptr<ContactPenalty> make_region_contact(const fg::Network& net, fg::Index point_offset,
                                                    ContactParams params);

}  // namespace ib
