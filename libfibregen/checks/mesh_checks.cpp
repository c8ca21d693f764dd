#include "checks/mesh_checks.hpp"

#include "element/quad_reconstruction.hpp"
#include "mesh/edge_map.hpp"
#include "network/input_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace fg {
namespace {

std::string node_at(const QuadMesh& mesh, MeshIndex n) {
  const auto x = mesh.nodes.col(n);
  return fmt::format("node {} at ({:.6g}, {:.6g}, {:.6g}) m", n, x[0], x[1], x[2]);
}

std::string quad_description(const QuadMesh& mesh, MeshIndex q) {
  std::string s = fmt::format("quad {} of surface '{}' (", q,
                              mesh.surface_names[static_cast<std::size_t>(mesh.quad_surface[static_cast<std::size_t>(q)])]);
  for (int a = 0; a < 4; ++a) s += (a ? "; " : "") + node_at(mesh, mesh.quads(a, q));
  return s + ")";
}

// Sort the nodes along a generic direction d, then compare neighbours whose projections lie
// within the tolerance: O(N log N). Along a coordinate axis a structured grid would put whole
// rows of nodes into one window (O(N^1.5)); along d, distinct nodes rarely project closer
// than the tolerance.
MeshIndex merge_duplicate_nodes(QuadMesh& mesh) {
  const MeshIndex n = mesh.num_nodes();
  if (n == 0) return 0;
  const double diagonal = (mesh.nodes.rowwise().maxCoeff() - mesh.nodes.rowwise().minCoeff()).norm();
  const double tol = 1e-9 * diagonal;
  const Eigen::Vector3d d = Eigen::Vector3d(1.0, 0.6180339887498949, 0.3819660112501051).normalized();
  const Eigen::VectorXd projection = mesh.nodes.transpose() * d;
  std::vector<MeshIndex> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), MeshIndex{0});
  std::sort(order.begin(), order.end(), [&](MeshIndex a, MeshIndex b) { return projection[a] < projection[b]; });
  std::vector<MeshIndex> target(static_cast<std::size_t>(n));
  std::iota(target.begin(), target.end(), MeshIndex{0});
  MeshIndex merged = 0;
  auto root = [&](MeshIndex k) {
    while (target[static_cast<std::size_t>(k)] != k) k = target[static_cast<std::size_t>(k)];
    return k;
  };
  for (std::size_t i = 0; i < order.size(); ++i) {
    const MeshIndex a = order[i];
    for (std::size_t j = i + 1; j < order.size() && projection[order[j]] - projection[a] <= tol; ++j) {
      const MeshIndex b = order[j];
      if ((mesh.nodes.col(a) - mesh.nodes.col(b)).norm() > tol) continue;
      // Union of the two clusters, rooted at the smallest index.
      const MeshIndex ra = root(a), rb = root(b);
      if (ra == rb) continue;
      target[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
    }
  }
  for (MeshIndex k = 0; k < n; ++k) {  // resolve chains to their root
    MeshIndex r = k;
    while (target[static_cast<std::size_t>(r)] != r) r = target[static_cast<std::size_t>(r)];
    if (r != k) ++merged;
    target[static_cast<std::size_t>(k)] = r;
  }
  if (merged == 0) return 0;
  for (Eigen::Index k = 0; k < mesh.quads.size(); ++k) mesh.quads.data()[k] = target[static_cast<std::size_t>(mesh.quads.data()[k])];
  for (auto& c : mesh.curves)
    for (auto& l : c.lines) l = {target[static_cast<std::size_t>(l[0])], target[static_cast<std::size_t>(l[1])]};
  for (auto& p : mesh.points) {
    for (auto& node : p.nodes) node = target[static_cast<std::size_t>(node)];
    std::sort(p.nodes.begin(), p.nodes.end());
    p.nodes.erase(std::unique(p.nodes.begin(), p.nodes.end()), p.nodes.end());
  }
  return merged;
}

void check_degenerate(const QuadMesh& mesh, const std::string& where) {
  for (MeshIndex q = 0; q < mesh.num_quads(); ++q) {
    const auto n = mesh.quads.col(q);
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        if (n[a] == n[b])
          throw InputError(fmt::format("{}: degenerate element: {} repeats node {}", where, quad_description(mesh, q), n[a]));
    const QuadNodes N = quad_corners(mesh, q);
    double lmax = 0;
    for (int a = 0; a < 4; ++a) lmax = std::max(lmax, (N[static_cast<std::size_t>((a + 1) % 4)] - N[static_cast<std::size_t>(a)]).norm());
    const double area = quad_vector_area(N).norm();
    if (!(area >= 1e-8 * lmax * lmax) || !(lmax > 0))
      throw InputError(fmt::format("{}: degenerate element: {} has area {:.3e} m^2, below the tolerance 1e-8 l_max^2 "
                                   "= {:.3e} m^2", where, quad_description(mesh, q), area, 1e-8 * lmax * lmax));
  }
}

// Edge adjacency: for each distinct edge, up to two (quad, direction) uses.
struct EdgeUses {
  EdgeMap index;
  std::vector<MeshIndex> quad;   // 2 per edge: the quads using it (-1 if none)
  std::vector<signed char> dir;  // +1 if the quad runs it from the smaller node to the larger
};

EdgeUses edge_uses(const QuadMesh& mesh, const std::string& where) {
  EdgeUses e{EdgeMap(static_cast<std::size_t>(2 * mesh.num_quads() + 16)), {}, {}};
  e.quad.reserve(static_cast<std::size_t>(4 * mesh.num_quads()));
  e.dir.reserve(static_cast<std::size_t>(4 * mesh.num_quads()));
  for (MeshIndex q = 0; q < mesh.num_quads(); ++q) {
    for (int a = 0; a < 4; ++a) {
      const MeshIndex n1 = mesh.quads(a, q), n2 = mesh.quads((a + 1) % 4, q);
      const auto [edge, inserted] = e.index.try_emplace(n1, n2, static_cast<MeshIndex>(e.quad.size() / 2));
      const auto slot = static_cast<std::size_t>(2 * edge);
      const signed char d = n1 < n2 ? 1 : -1;
      if (inserted) {
        e.quad.insert(e.quad.end(), {q, -1});
        e.dir.insert(e.dir.end(), {d, 0});
      } else if (e.quad[slot + 1] < 0) {
        e.quad[slot + 1] = q;
        e.dir[slot + 1] = d;
      } else {
        throw InputError(fmt::format("{}: non-manifold edge from {} to {}: it is an edge of quads {}, {} and {} "
                                     "(an edge may have at most two quads)", where, node_at(mesh, n1),
                                     node_at(mesh, n2), e.quad[slot], e.quad[slot + 1], q));
      }
    }
  }
  return e;
}

void flip(QuadMesh& mesh, MeshIndex q) { std::swap(mesh.quads(1, q), mesh.quads(3, q)); }

// Breadth-first over each connected patch of a surface: flip[q] = whether q must be reversed
// to agree with the patch's first quad; then keep whichever orientation the majority has.
MeshIndex orient_surfaces(QuadMesh& mesh, const EdgeUses& e, const std::string& where) {
  const MeshIndex nq = mesh.num_quads();
  std::vector<signed char> state(static_cast<std::size_t>(nq), -1);  // -1 unvisited, 0 keep, 1 flip
  MeshIndex flipped = 0;
  std::vector<MeshIndex> patch;
  for (MeshIndex seed = 0; seed < nq; ++seed) {
    if (state[static_cast<std::size_t>(seed)] >= 0) continue;
    patch.assign(1, seed);
    state[static_cast<std::size_t>(seed)] = 0;
    const int surface = mesh.quad_surface[static_cast<std::size_t>(seed)];
    for (std::size_t head = 0; head < patch.size(); ++head) {
      const MeshIndex q = patch[head];
      for (int a = 0; a < 4; ++a) {
        const MeshIndex n1 = mesh.quads(a, q), n2 = mesh.quads((a + 1) % 4, q);
        const auto slot = static_cast<std::size_t>(2 * e.index.find(n1, n2));
        const int mine = e.quad[slot] == q ? 0 : 1;
        const MeshIndex other = e.quad[slot + 1 - static_cast<std::size_t>(mine)];
        if (other < 0 || mesh.quad_surface[static_cast<std::size_t>(other)] != surface) continue;
        // Consistent neighbours run the shared edge in opposite directions.
        const bool same_direction = e.dir[slot] == e.dir[slot + 1];
        const signed char want = static_cast<signed char>(state[static_cast<std::size_t>(q)] ^ (same_direction ? 1 : 0));
        signed char& s = state[static_cast<std::size_t>(other)];
        if (s < 0) {
          s = want;
          patch.push_back(other);
        } else if (s != want) {
          throw InputError(fmt::format("{}: surface '{}' cannot be oriented consistently (a Moebius-like band): "
                                       "quads {} and {} disagree across the edge from {} to {}", where,
                                       mesh.surface_names[static_cast<std::size_t>(surface)], q, other,
                                       node_at(mesh, n1), node_at(mesh, n2)));
        }
      }
    }
    MeshIndex to_flip = 0;
    for (MeshIndex q : patch) to_flip += state[static_cast<std::size_t>(q)];
    const bool invert = 2 * to_flip > static_cast<MeshIndex>(patch.size());
    for (MeshIndex q : patch)
      if ((state[static_cast<std::size_t>(q)] == 1) != invert) {
        flip(mesh, q);
        ++flipped;
      }
  }
  return flipped;
}

}  // namespace

MeshRepairCounts check_and_repair_mesh(QuadMesh& mesh, const std::string& where, std::vector<std::string>& warnings) {
  MeshRepairCounts counts;
  counts.merged_nodes = merge_duplicate_nodes(mesh);
  if (counts.merged_nodes > 0)
    warnings.push_back(fmt::format("{}: merged {} duplicate nodes (closer than 1e-9 of the mesh's size)", where,
                                   counts.merged_nodes));
  check_degenerate(mesh, where);
  const EdgeUses uses = edge_uses(mesh, where);
  counts.flipped_quads = orient_surfaces(mesh, uses, where);
  if (counts.flipped_quads > 0)
    warnings.push_back(fmt::format("{}: flipped {} quads to orient each surface consistently", where,
                                   counts.flipped_quads));
  return counts;
}

}  // namespace fg
