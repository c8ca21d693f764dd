#pragma once
// Test helper: a fibre network built from a quad mesh per Eq. 6 of the paper (edge
// midpoints shared between neighbouring elements, a centre point per element, four
// segments s = 2 E h A_E / l^2 with rest length l/2), independent of fibregen's builder,
// plus the meshes the force and static tests need (flat grids, a cube, a sphere, a polar
// disc). Boundary edges (used by one quad) can be clamped with tethers.

#include "network/network.hpp"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace ib::test {

struct QuadMesh {
  Eigen::Matrix3Xd nodes;                     // 3 x #nodes [m]
  std::vector<std::array<fg::Index, 4>> quads;  // N1..N4 counter-clockwise about the normal
  std::vector<fg::Index> region;              // region of each quad (empty: all 0)
};

struct QuadNet {
  fg::Network net;
  // For each network point, the mesh nodes it is the mean of (2 for an edge midpoint,
  // 4 for a centre): positions of a deformed mesh follow from Eq. 6.
  std::vector<std::vector<fg::Index>> parents;
  std::vector<fg::Index> boundary_points;  // midpoints of edges used by one quad

  Eigen::Matrix3Xd points_of_nodes(const Eigen::Matrix3Xd& nodes) const;
};

// regions: names of the regions (one material per region, E [Pa] and h [m] for all).
QuadNet build_quad_net(const QuadMesh& mesh, double E, double h,
                       const std::vector<std::string>& regions = {"membrane"});

// Tethers (anchor = current position, stiffness k [N/m]) on every boundary point.
void clamp_boundary(QuadNet& q, double k);

// [0, Lx] x [0, Ly] at z = z0, nx x ny quads, normal +z.
QuadMesh square_grid(double Lx, double Ly, int nx, int ny, double z0 = 0.0);
// Two such grids of n x n quads, at z = 0 (region 0) and z = gap (region 1), sharing no node.
QuadMesh two_sheets(double Lx, double Ly, int n, double gap);
// The surface of the cube [-a, a]^3, n x n quads a face, outward normals.
QuadMesh cube_surface(double a, int n);
// The cube surface projected onto the sphere of radius R (outward normals).
QuadMesh sphere_surface(double R, int n);
// The disc of radius R in z = 0, nr rings x nt sectors of quads; the innermost ring's
// quads have their first edge collapsed onto the centre node (N1 = N2), so radial fibres
// meet at one centre point. Fibre 1 is radial, fibre 2 hoop; normal +z.
QuadMesh polar_disc(double R, int nr, int nt);

}  // namespace ib::test
