#include "quad_net.hpp"

#include "element/quad_reconstruction.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace ib::test {

Eigen::Matrix3Xd QuadNet::points_of_nodes(const Eigen::Matrix3Xd& nodes) const {
  Eigen::Matrix3Xd X(3, static_cast<Eigen::Index>(parents.size()));
  for (std::size_t k = 0; k < parents.size(); ++k) {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (const fg::Index n : parents[k]) x += nodes.col(n);
    X.col(static_cast<Eigen::Index>(k)) = x / static_cast<double>(parents[k].size());
  }
  return X;
}

QuadNet build_quad_net(const QuadMesh& mesh, double E, double h,
                       const std::vector<std::string>& regions) {
  QuadNet q;
  fg::Network& net = q.net;
  for (std::size_t r = 0; r < regions.size(); ++r) {
    net.materials.push_back({regions[r], E, h});
    net.regions.push_back({regions[r], static_cast<fg::Index>(r)});
  }
  std::map<std::pair<fg::Index, fg::Index>, fg::Index> edge_point;  // sorted node pair -> point
  std::map<std::pair<fg::Index, fg::Index>, int> edge_uses;
  std::vector<Eigen::Vector3d> pts;
  auto midpoint = [&](fg::Index n1, fg::Index n2) {
    const auto key = std::minmax(n1, n2);
    ++edge_uses[key];
    auto [it, fresh] = edge_point.try_emplace(key, static_cast<fg::Index>(pts.size()));
    if (fresh) {
      pts.push_back((mesh.nodes.col(n1) + mesh.nodes.col(n2)) / 2);
      q.parents.push_back({n1, n2});
    }
    return it->second;
  };
  for (std::size_t e = 0; e < mesh.quads.size(); ++e) {
    const auto& Q = mesh.quads[e];
    const fg::QuadNodes N{mesh.nodes.col(Q[0]), mesh.nodes.col(Q[1]), mesh.nodes.col(Q[2]),
                          mesh.nodes.col(Q[3])};
    fg::Element el;
    el.region = mesh.region.empty() ? 0 : mesh.region[e];
    el.points = {midpoint(Q[0], Q[1]), midpoint(Q[2], Q[3]), midpoint(Q[0], Q[3]),
                 midpoint(Q[1], Q[2]), static_cast<fg::Index>(pts.size())};
    pts.push_back((N[0] + N[1] + N[2] + N[3]) / 4);
    q.parents.push_back({Q[0], Q[1], Q[2], Q[3]});
    el.area = fg::quad_vector_area(N).norm();
    el.recon = fg::reconstruction_coefficients(N);
    net.elements.push_back(el);
  }
  net.points.resize(3, static_cast<Eigen::Index>(pts.size()));
  for (std::size_t k = 0; k < pts.size(); ++k) net.points.col(static_cast<Eigen::Index>(k)) = pts[k];
  for (const fg::Element& el : net.elements) {
    const auto& p = el.points;
    for (const auto& [end1, end2] : {std::pair{p[0], p[1]}, std::pair{p[2], p[3]}}) {
      const double l = (net.points.col(end1) - net.points.col(p[4])).norm() +
                       (net.points.col(p[4]) - net.points.col(end2)).norm();
      const double s = 2 * E * h * el.area / (l * l);
      net.segments.push_back({end1, p[4], s, (net.points.col(end1) - net.points.col(p[4])).norm()});
      net.segments.push_back({p[4], end2, s, (net.points.col(end2) - net.points.col(p[4])).norm()});
    }
  }
  for (const auto& [key, uses] : edge_uses)
    if (uses == 1) q.boundary_points.push_back(edge_point.at(key));
  return q;
}

void clamp_boundary(QuadNet& q, double k) {
  for (const fg::Index p : q.boundary_points) q.net.tethers.push_back({p, q.net.points.col(p), k});
}

QuadMesh square_grid(double Lx, double Ly, int nx, int ny, double z0) {
  QuadMesh m;
  m.nodes.resize(3, (nx + 1) * (ny + 1));
  auto id = [&](int i, int j) { return static_cast<fg::Index>(j * (nx + 1) + i); };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.nodes.col(id(i, j)) << Lx * i / nx, Ly * j / ny, z0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return m;
}

QuadMesh two_sheets(double Lx, double Ly, int n, double gap) {
  QuadMesh m = square_grid(Lx, Ly, n, n);
  const QuadMesh top = square_grid(Lx, Ly, n, n, gap);
  const auto n0 = m.nodes.cols();
  m.nodes.conservativeResize(3, 2 * n0);
  m.nodes.rightCols(n0) = top.nodes;
  m.region.assign(m.quads.size(), 0);
  for (auto q : top.quads) {
    for (auto& k : q) k += n0;
    m.quads.push_back(q);
    m.region.push_back(1);
  }
  return m;
}

QuadMesh cube_surface(double a, int n) {
  QuadMesh m;
  std::map<std::array<long, 3>, fg::Index> node_of;  // integer lattice coordinates -> node
  std::vector<Eigen::Vector3d> nodes;
  auto node = [&](const std::array<long, 3>& c) {
    auto [it, fresh] = node_of.try_emplace(c, static_cast<fg::Index>(nodes.size()));
    if (fresh) nodes.emplace_back(a * (2.0 * c[0] / n - 1), a * (2.0 * c[1] / n - 1), a * (2.0 * c[2] / n - 1));
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // (u, v, axis) right-handed
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          auto corner = [&](int di, int dj) {
            std::array<long, 3> c{};
            c[static_cast<std::size_t>(axis)] = side * n;
            c[static_cast<std::size_t>(u)] = i + di;
            c[static_cast<std::size_t>(v)] = j + dj;
            return node(c);
          };
          std::array<fg::Index, 4> Q{corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)};
          if (side == 0) std::swap(Q[1], Q[3]);  // outward normal on the low face
          m.quads.push_back(Q);
        }
    }
  m.nodes.resize(3, static_cast<Eigen::Index>(nodes.size()));
  for (std::size_t k = 0; k < nodes.size(); ++k) m.nodes.col(static_cast<Eigen::Index>(k)) = nodes[k];
  return m;
}

QuadMesh sphere_surface(double R, int n) {
  QuadMesh m = cube_surface(1.0, n);
  for (Eigen::Index k = 0; k < m.nodes.cols(); ++k) m.nodes.col(k) = R * m.nodes.col(k).normalized();
  return m;
}

QuadMesh polar_disc(double R, int nr, int nt) {
  QuadMesh m;
  m.nodes.resize(3, 1 + nr * nt);
  m.nodes.col(0).setZero();
  auto id = [&](int ring, int k) {  // ring 1..nr
    return static_cast<fg::Index>(1 + (ring - 1) * nt + (k % nt));
  };
  for (int ring = 1; ring <= nr; ++ring)
    for (int k = 0; k < nt; ++k) {
      const double r = R * ring / nr, th = 2 * std::numbers::pi * k / nt;
      m.nodes.col(id(ring, k)) << r * std::cos(th), r * std::sin(th), 0.0;
    }
  for (int ring = 1; ring <= nr; ++ring)
    for (int k = 0; k < nt; ++k) {
      // N1-N2 on the inner circle, N3-N4 on the outer: fibre 1 (a1 -> a3) is radial.
      const fg::Index n1 = ring == 1 ? 0 : id(ring - 1, k + 1), n2 = ring == 1 ? 0 : id(ring - 1, k);
      m.quads.push_back({n1, n2, id(ring, k), id(ring, k + 1)});
    }
  return m;
}

}  // namespace ib::test
