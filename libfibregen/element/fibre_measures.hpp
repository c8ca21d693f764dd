#pragma once
// Strain and stress of the fibres of an element and of chord segments (Section 2.3.1).
//
// A leaflet fibre alpha of element E is the path p^1 - p^2 - p^3 (a1-c-a3 or b1-c-b3) made
// of two springs with stiffness s and rest length r (s = 2 E h A_E / l^2, r = l/2 when built
// by fibregen). Its measures:
//   stretch  lambda = (|p^2 - p^1| + |p^3 - p^2|) / (r1 + r2)   (both segments)
//   force    F = (F1 + F2) / 2,  Fk = sk (|segment k| - rk)     (signed, tension > 0)
//   Piola    P = |F| / A~,  A~ = h A_E / l,  l = r1 + r2        (Section 2.3.1)
// For equal springs F is the force of the two springs in series. For a uniform stretch
// lambda, F = s (lambda - 1) l/2 = E h A_E (lambda - 1)/l, hence P = E (lambda - 1) (the check
// in the tests). Strains are relative to the rest lengths (the stress-free state).

#include <Eigen/Core>

#include <array>

namespace fg {

// One spring as seen in the current state.
struct SpringState {
  double length = 0.0;       // current length [m]
  double rest_length = 0.0;  // [m]
  double stiffness = 0.0;    // [N/m]

  double stretch() const { return length / rest_length; }
  double force() const { return stiffness * (length - rest_length); }  // [N], tension > 0
};

struct FibreMeasures {
  double stretch = 1.0;                     // whole fibre, both segments [-]
  double strain = 0.0;                      // stretch - 1 [-]
  std::array<double, 2> segment_stretch{};  // p^1-p^2 and p^2-p^3 [-]
  double force = 0.0;                       // signed mean spring force [N]
  double piola = 0.0;                       // |F| / A~ [Pa]
};

// `first`, `second`: the fibre's two springs in path order; h the thickness [m], area the
// element's undeformed area A_E [m^2].
FibreMeasures fibre_measures(const SpringState& first, const SpringState& second, double h,
                             double area);

// A chord segment: stress = tension / chord cross-section [Pa].
inline double chord_stress(const SpringState& s, double chord_area) { return s.force() / chord_area; }

}  // namespace fg
