#pragma once
// The fibre network: the contract between fibregen, ibsolve and ibpost
// (docs/network-format.md). Plain data, SI units throughout (m, N/m, Pa).
//
// Built per Eq. 6 of the paper: each quad element E contributes five points
//   a1 = (N1+N2)/2, a3 = (N3+N4)/2   (fibre 1)
//   b1 = (N1+N4)/2, b3 = (N2+N3)/2   (fibre 2)
//   c  = (N1+N2+N3+N4)/4             (the centre, shared by both fibres)
// and four segments a1-c, c-a3, b1-c, c-b3 with stiffness s = 2 E h A_E / l^2 and
// rest length l/2 (l the whole fibre's length). Edge midpoints are shared between
// neighbouring elements, so fibres run continuously across the mesh.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fg {

using Index = std::int64_t;

struct Material {
  std::string name;
  double E = 0.0;          // Young's modulus [Pa]
  double thickness = 0.0;  // leaflet thickness h [m]
};

struct Region {
  std::string name;  // physical-group name, e.g. "anterior"
  Index material = 0;  // index into Network::materials
};

// A linear spring between two points: force s (|X_j - X_i| - rest_length) along the segment.
struct Segment {
  Index i = 0, j = 0;
  double stiffness = 0.0;    // s [N/m]
  double rest_length = 0.0;  // [m]
};

// One quad of the source mesh, kept for reconstruction (Eqs. 7-8), pressure loads and
// post-processing. points = {a1, a3, b1, b3, c} as above.
struct Element {
  Index region = 0;
  std::array<Index, 5> points{};
  double area = 0.0;                               // A_E of the undeformed quad [m^2]
  Eigen::Vector3d recon = Eigen::Vector3d::Zero();  // (alpha, beta, gamma) of Eq. 7
};

// A chord: a path of points (leaflet points where it runs through the leaflet, its own
// points outside); segments are indices into Network::segments, in path order.
struct Chord {
  std::string name;
  double E = 0.0;     // [Pa]
  double area = 0.0;  // cross-section A_c [m^2]
  std::vector<Index> points;
  std::vector<Index> segments;
};

// A tethering spring from a point to a fixed anchor (Section 2.1).
struct Tether {
  Index point = 0;
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();  // [m]
  double stiffness = 0.0;                           // [N/m]
};

// A bending beam along a fibre line (beyond the paper, which has no bending stiffness; issue 8):
// three consecutive points i-k-j of a fibre (an element's a1-c-a3 or b1-c-b3, or the centres
// of two neighbouring elements and their shared edge midpoint) with the energy
//   W = stiffness/2 |X_i - 2 X_k + X_j - C|^2,
// the discrete form of the beam energy EI/2 |X''|^2 ds with stiffness = EI / ds^3. The rest
// curvature vector C is stored in the beam's own orthonormal frame (t, w, n):
//   t = (X_j - X_i) / |X_j - X_i|                     along the fibre line,
//   w = the part of X_frame - X_k normal to t, unit   across it (in the surface),
//   n = t x w                                          (the surface normal),
// and rotates with it, so a rigid motion of a curved beam costs nothing. rest_curvature = 0
// makes the beam straight at rest.
struct Beam {
  Index i = 0, k = 0, j = 0;  // the fibre line's points, k in the middle
  Index frame = 0;            // a fourth point off the line that fixes w (and so n)
  double stiffness = 0.0;     // [N/m]
  Eigen::Vector3d rest_curvature = Eigen::Vector3d::Zero();  // (C.t, C.w, C.n) [m]
};

struct Source {
  std::string mesh;       // file name of the source mesh
  std::string sha256;     // of the source mesh file's bytes
  std::string generator;  // "fibregen X.Y.Z"
  std::string config;     // the resolved fibregen config as JSON text ("" if none)
};

struct Network {
  Source source;
  std::vector<Material> materials;
  std::vector<Region> regions;
  Eigen::Matrix3Xd points;  // 3 x #points, column k = position of point k [m]
  std::vector<Segment> segments;
  std::vector<Element> elements;
  std::vector<Chord> chords;
  std::vector<Tether> tethers;
  std::vector<Beam> beams;  // optional in the file ("beams"); empty = no bending (the paper's model)

  Index num_points() const { return points.cols(); }
};

inline constexpr const char* network_format_name = "fibre-network";
inline constexpr int network_format_version = 1;

}  // namespace fg
