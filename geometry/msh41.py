"""Minimal reader for gmsh's ASCII .msh 4.1 files, and quad-mesh checks.

Used by tests/geometry/check_geometry.py and scripts/plot_meshes.py. Needs numpy
(Debian's python3-numpy: run with /usr/bin/python3).

read_msh(path) -> Mesh with
  nodes       {tag: (x, y, z)} as an (N, 3) array `xyz` plus `index` {tag: row}
  elements    list of Block(dim, entity, type, tags (M,), conn (M, k) node tags)
  physicals   {(dim, tag): name}
  entity_phys {(dim, entity): [physical tags]}
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

# gmsh element type -> number of nodes (the linear ones this project uses)
NODES_PER_TYPE = {1: 2, 2: 3, 3: 4, 15: 1}
TYPE_NAME = {1: "line", 2: "triangle", 3: "quad", 15: "point"}


@dataclass
class Block:
    dim: int
    entity: int
    type: int
    tags: np.ndarray
    conn: np.ndarray


@dataclass
class Mesh:
    xyz: np.ndarray
    index: dict
    blocks: list = field(default_factory=list)
    physicals: dict = field(default_factory=dict)
    entity_phys: dict = field(default_factory=dict)

    def group_names(self, dim: int) -> list:
        return sorted(name for (d, _), name in self.physicals.items() if d == dim)

    def group_blocks(self, dim: int, name: str) -> list:
        """Element blocks of the entities in physical group `name` of dimension `dim`."""
        tags = {t for (d, t), n in self.physicals.items() if d == dim and n == name}
        return [b for b in self.blocks if b.dim == dim
                and tags & set(self.entity_phys.get((dim, b.entity), []))]

    def group_conn(self, dim: int, name: str) -> np.ndarray:
        """Node-tag connectivity of all elements of a physical group (rows of equal size)."""
        blocks = self.group_blocks(dim, name)
        if not blocks:
            return np.zeros((0, 0), dtype=np.int64)
        widths = {b.conn.shape[1] for b in blocks}
        if len(widths) > 1:
            raise ValueError(f"group {name!r} mixes element kinds")
        return np.vstack([b.conn for b in blocks])

    def coords(self, node_tags) -> np.ndarray:
        return self.xyz[[self.index[int(t)] for t in np.ravel(node_tags)]].reshape(
            np.shape(node_tags) + (3,))


def _tokens(lines, start, end):
    return " ".join(lines[start:end]).split()


def read_msh(path: str) -> Mesh:
    with open(path, encoding="ascii") as f:
        lines = f.read().splitlines()
    sections = {}
    i = 0
    while i < len(lines):
        line = lines[i].strip()
        if line.startswith("$") and not line.startswith("$End"):
            name = line[1:]
            j = i + 1
            while not lines[j].strip() == "$End" + name:
                j += 1
            sections[name] = (i + 1, j)
            i = j
        i += 1
    fmt = lines[sections["MeshFormat"][0]].split()
    if not fmt[0].startswith("4.1") or fmt[1] != "0":
        raise ValueError(f"{path}: expected ASCII msh 4.1, found version {fmt[0]} file-type {fmt[1]}")

    physicals = {}
    if "PhysicalNames" in sections:
        s, e = sections["PhysicalNames"]
        for line in lines[s + 1:e]:
            parts = line.split(maxsplit=2)
            physicals[(int(parts[0]), int(parts[1]))] = parts[2].strip().strip('"')

    entity_phys = {}
    s, e = sections["Entities"]
    tok = _tokens(lines, s, e)
    counts = [int(t) for t in tok[:4]]
    p = 4
    for dim, count in enumerate(counts):
        for _ in range(count):
            tag = int(tok[p])
            p += 1 + (3 if dim == 0 else 6)
            nphys = int(tok[p])
            entity_phys[(dim, tag)] = [int(t) for t in tok[p + 1:p + 1 + nphys]]
            p += 1 + nphys
            if dim > 0:
                nb = int(tok[p])
                p += 1 + nb

    s, e = sections["Nodes"]
    tok = _tokens(lines, s, e)
    nblocks, nnodes = int(tok[0]), int(tok[1])
    xyz = np.zeros((nnodes, 3))
    tags = np.zeros(nnodes, dtype=np.int64)
    p, row = 4, 0
    for _ in range(nblocks):
        parametric, n = int(tok[p + 2]), int(tok[p + 3])
        if parametric:
            raise ValueError(f"{path}: parametric node blocks are not supported")
        p += 4
        tags[row:row + n] = [int(t) for t in tok[p:p + n]]
        p += n
        xyz[row:row + n] = np.array(tok[p:p + 3 * n], dtype=float).reshape(n, 3)
        p += 3 * n
        row += n
    index = {int(t): k for k, t in enumerate(tags)}

    blocks = []
    s, e = sections["Elements"]
    tok = _tokens(lines, s, e)
    nblocks = int(tok[0])
    p = 4
    for _ in range(nblocks):
        dim, entity, etype, n = (int(t) for t in tok[p:p + 4])
        p += 4
        k = NODES_PER_TYPE.get(etype)
        if k is None:
            raise ValueError(f"{path}: element type {etype} (entity {dim}/{entity}) not supported")
        data = np.array(tok[p:p + n * (k + 1)], dtype=np.int64).reshape(n, k + 1)
        p += n * (k + 1)
        blocks.append(Block(dim, entity, etype, data[:, 0], data[:, 1:]))
    return Mesh(xyz, index, blocks, physicals, entity_phys)


# ---- checks ------------------------------------------------------------------------------

def quad_problems(mesh: Mesh, rel_area_tol: float = 1e-3, max_angle_deg: float = 170.0) -> list:
    """Degenerate or badly shaped quads: repeated nodes, area below rel_area_tol times the
    median, a corner angle above max_angle_deg, or a corner with negative orientation
    (non-convex / folded). Returns human-readable messages."""
    problems = []
    quads = [b for b in mesh.blocks if b.dim == 2]
    for b in quads:
        if b.type != 3:
            problems.append(f"surface {b.entity}: {len(b.tags)} elements of type "
                            f"{TYPE_NAME.get(b.type, b.type)} (quads only wanted)")
    quads = [b for b in quads if b.type == 3]
    if not quads:
        return problems + ["no quads"]
    conn = np.vstack([b.conn for b in quads])
    tags = np.concatenate([b.tags for b in quads])
    x = mesh.coords(conn)                                   # (M, 4, 3)
    rep = np.array([len(set(r)) < 4 for r in conn])
    for t in tags[rep]:
        problems.append(f"quad {t}: repeated node")
    d1 = x[:, 2] - x[:, 0]
    d2 = x[:, 3] - x[:, 1]
    nrm = 0.5 * np.cross(d1, d2)
    area = np.linalg.norm(nrm, axis=1)
    med = np.median(area)
    for t, a in zip(tags[area < rel_area_tol * med], area[area < rel_area_tol * med]):
        problems.append(f"quad {t}: area {a:.3g} below {rel_area_tol} x median {med:.3g}")
    unit_n = nrm / np.maximum(area, 1e-300)[:, None]
    for c in range(4):
        e_prev = x[:, c] - x[:, (c - 1) % 4]
        e_next = x[:, (c + 1) % 4] - x[:, c]
        turn = np.einsum("ij,ij->i", np.cross(e_prev, e_next), unit_n)
        cosang = -np.einsum("ij,ij->i", e_prev, e_next) / np.maximum(
            np.linalg.norm(e_prev, axis=1) * np.linalg.norm(e_next, axis=1), 1e-300)
        ang = np.degrees(np.arccos(np.clip(cosang, -1, 1)))
        bad = (turn <= 0) | (ang > max_angle_deg)
        for t, a in zip(tags[bad], ang[bad]):
            problems.append(f"quad {t}: corner {c} angle {a:.1f} deg or folded")
    return problems


def edge_use(conn: np.ndarray) -> dict:
    """{(min, max) node pair: [(+1 or -1 direction), ...]} over the quads' edges."""
    use = {}
    for r in conn:
        for c in range(4):
            a, b = int(r[c]), int(r[(c + 1) % 4])
            key = (a, b) if a < b else (b, a)
            use.setdefault(key, []).append(1 if a < b else -1)
    return use


def surface_topology(conn: np.ndarray) -> dict:
    """Counts of boundary edges, non-manifold edges and edges traversed twice in the same
    direction (inconsistent orientation) over a set of quads."""
    use = edge_use(conn)
    return {
        "boundary": sum(1 for v in use.values() if len(v) == 1),
        "nonmanifold": sum(1 for v in use.values() if len(v) > 2),
        "misoriented": sum(1 for v in use.values() if len(v) == 2 and v[0] == v[1]),
        "edges": len(use),
    }


def min_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Smallest distance between two point sets (brute force in chunks of a; O(len(a) len(b))
    time, about 64 len(b) doubles of memory: fine for the test meshes)."""
    best = np.inf
    for k in range(0, len(a), 64):
        d = np.linalg.norm(a[k:k + 64, None, :] - b[None, :, :], axis=2)
        best = min(best, float(d.min()))
    return best


def fibre_points(mesh: Mesh, conn: np.ndarray) -> np.ndarray:
    """Eq. 6 fibre points of a set of quads: unique edge midpoints and element centres."""
    x = mesh.coords(conn)
    mids = {}
    for r, xe in zip(conn, x):
        for c in range(4):
            a, b = int(r[c]), int(r[(c + 1) % 4])
            mids[(min(a, b), max(a, b))] = 0.5 * (xe[c] + xe[(c + 1) % 4])
    centres = x.mean(axis=1)
    return np.vstack([np.array(list(mids.values())), centres])
