#!/usr/bin/python3
"""Checks one geometry generator (geometry/*.geo) end to end; run by ctest (issue 6).

  check_geometry.py CASE --gmsh GMSH --work DIR [--fibregen FIBREGEN]

1. Meshes the .geo with the gmsh CLI at a coarse size (`-setnumber` parameters), fails on
   any gmsh "Error" line.
2. Reads the .msh 4.1 and checks: the physical groups are the designed ones, every
   surface element is a quad, none degenerate (repeated node, area < 1e-3 x median, a
   corner above 170 deg or folded), each surface consistently oriented and manifold,
   closed surfaces closed with outward normals, valve leaflets with normals upstream (-z).
3. The gap check at the example's fluid grid spacing H: the smallest distance between the
   Eq. 6 fibre points of two leaflets is at least the designed gap and at least 2 H.
4. With --fibregen: runs fibregen on the mesh with the example's config and
   --grid-spacing H; it must exit 0 with no warning, and the network must hold the designed
   numbers of chords and tethered points and the designed regions.
Prints what it measured. Exit 0 when every check passes.
"""
from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "geometry"))
import msh41  # noqa: E402

EX = os.path.join(ROOT, "examples")

# name: geo, coarse -setnumber parameters, surfaces, curves, points, and what to expect.
#   tethered: the curve/point groups whose fibre points fibregen must tether ("surface:X"
#             for a fully tethered surface); normals: "up" (-z), "out" (closed), None
#   gap_pairs: region pairs with the designed gap (mm); H: the example's grid spacing (mm)
CASES = {
    "membrane_square": dict(geo="membrane_square.geo", set={"mesh_size": 1.0},
                            surfaces=["leaflet"], curves=["clamp"], points=[],
                            config=f"{EX}/membrane/fibregen_square.json", tethered=["clamp"]),
    "membrane_circle": dict(geo="membrane_circle.geo", set={"mesh_size": 1.0},
                            surfaces=["leaflet"], curves=["clamp"], points=[],
                            config=f"{EX}/membrane/fibregen_circle.json", tethered=["clamp"]),
    "sphere": dict(geo="sphere.geo", set={"mesh_size": 1.0}, surfaces=["sphere"], curves=[],
                   points=[], closed=True, normals="out", tethered=[]),
    "ellipsoid": dict(geo="ellipsoid.geo", set={"mesh_size": 1.5}, surfaces=["ellipsoid"],
                      curves=[], points=[], closed=True, normals="out", tethered=[],
                      on_ellipsoid=(7.5, 5.0, 5.0)),
    "tube": dict(geo="tube.geo", set={"mesh_size": 5.0}, surfaces=["tube"], curves=["tube_ends"],
                 points=[], config=f"{EX}/aortic/fibregen_tube.json", tethered=["surface:tube"]),
    "mitral_housing": dict(geo="mitral_housing.geo", set={"mesh_size": 3.0},
                           surfaces=["housing", "post_strips"], curves=["rim", "d_annulus"],
                           points=[], config=f"{EX}/mitral/fibregen_housing.json",
                           tethered=["surface:housing", "surface:post_strips"]),
    "aortic_housing": dict(geo="aortic_housing.geo", set={"mesh_size": 3.0},
                           surfaces=["frame_wall", "housing"], curves=["rim"], points=[],
                           config=f"{EX}/aortic/fibregen_housing.json",
                           tethered=["surface:frame_wall", "surface:housing"]),
    # the static example: gap 1.5 mm, H = 40 mm / 64
    "aortic_valve": dict(geo="aortic_valve.geo", set={"mesh_size": 1.0},
                         surfaces=["leaflet_1", "leaflet_2", "leaflet_3"],
                         curves=["frame", "free_edge_1", "free_edge_2", "free_edge_3"], points=[],
                         config=f"{EX}/aortic/fibregen_valve.json", tethered=["frame"], normals="up",
                         gap=1.5, H=40.0 / 64,
                         gap_pairs=[("leaflet_1", "leaflet_2"), ("leaflet_2", "leaflet_3"),
                                    ("leaflet_1", "leaflet_3")]),
    # the dynamic examples: gap 2.5 mm, H = 80 mm / 72
    "aortic_valve_dynamic": dict(geo="aortic_valve.geo", set={"mesh_size": 1.2, "gap": 2.5},
                                 surfaces=["leaflet_1", "leaflet_2", "leaflet_3"],
                                 curves=["frame", "free_edge_1", "free_edge_2", "free_edge_3"],
                                 points=[], config=f"{EX}/aortic/fibregen_valve.json",
                                 tethered=["frame"], normals="up", gap=2.5, H=80.0 / 72,
                                 gap_pairs=[("leaflet_1", "leaflet_2"), ("leaflet_2", "leaflet_3"),
                                            ("leaflet_1", "leaflet_3")]),
    # normals_upstream = 0 flips the leaflets' normals downstream
    "aortic_valve_flipped": dict(geo="aortic_valve.geo", set={"mesh_size": 1.5, "normals_upstream": 0},
                                 surfaces=["leaflet_1", "leaflet_2", "leaflet_3"],
                                 curves=["frame", "free_edge_1", "free_edge_2", "free_edge_3"],
                                 points=[], config=f"{EX}/aortic/fibregen_valve.json",
                                 tethered=["frame"], normals="down"),
    "mitral_valve": dict(geo="mitral_valve.geo", set={"mesh_size": 1.0}, geo_direct=True,
                         surfaces=["anterior", "posterior"],
                         curves=["annulus", "posts", "free_edge_anterior", "free_edge_posterior",
                                 "chord_1", "chord_2", "chord_3", "chord_4"],
                         points=["papillary_1", "papillary_2"],
                         config=f"{EX}/mitral/fibregen_valve.json",
                         tethered=["annulus", "posts", "papillary_1", "papillary_2"],
                         normals="up", chords=4, gap=1.5, H=44.0 / 64,
                         gap_pairs=[("anterior", "posterior")]),
    "mitral_valve_dynamic": dict(geo="mitral_valve.geo", set={"mesh_size": 1.2, "gap": 2.5},
                                 surfaces=["anterior", "posterior"],
                                 curves=["annulus", "posts", "free_edge_anterior",
                                         "free_edge_posterior", "chord_1", "chord_2", "chord_3",
                                         "chord_4"],
                                 points=["papillary_1", "papillary_2"],
                                 config=f"{EX}/mitral/fibregen_valve.json",
                                 tethered=["annulus", "posts", "papillary_1", "papillary_2"],
                                 normals="up", chords=4, gap=2.5, H=80.0 / 72,
                                 gap_pairs=[("anterior", "posterior")]),
    # the chord count is a parameter: 3 anterior + 1 posterior, papillary points moved
    "mitral_valve_3_1": dict(geo="mitral_valve.geo",
                             set={"mesh_size": 1.0, "n_chords_anterior": 3, "n_chords_posterior": 1,
                                  "papillary_1_x": -6, "papillary_2_z": 20},
                             surfaces=["anterior", "posterior"],
                             curves=["annulus", "posts", "free_edge_anterior", "free_edge_posterior",
                                     "chord_1", "chord_2", "chord_3", "chord_4"],
                             points=["papillary_1", "papillary_2"],
                             config=f"{EX}/mitral/fibregen_valve.json",
                             tethered=["annulus", "posts", "papillary_1", "papillary_2"],
                             normals="up", chords=4, gap=1.5, H=44.0 / 64,
                             gap_pairs=[("anterior", "posterior")],
                             papillary={"papillary_1": (-6, 0, 25), "papillary_2": (8, 0, 20)},
                             chord_targets={"chord_1": "papillary_1", "chord_2": "papillary_1",
                                            "chord_3": "papillary_2", "chord_4": "papillary_1"}),
}

# pleated leaflets (scallop_depth > 0), otherwise the dynamic mitral case: the posterior free
# edge at least as long as the posterior annulus, so that leaflet can open without stretching
# (docs/validation.md, "Why the flow-4 mitral valve does not open"). The free edges are 2.5 mm
# apart; across the pleats the leaflets' fibre points come 1.3 um closer (2.4987 mm).
CASES["mitral_valve_scalloped"] = {**CASES["mitral_valve_dynamic"],
                                   "set": {"mesh_size": 1.2, "gap": 2.5, "scallop_depth": 2.5},
                                   "gap": 2.49,
                                   "free_edge_covers": {"free_edge_posterior": "posterior"}}


class Checker:
    def __init__(self, name: str):
        self.name = name
        self.failures = []

    def check(self, ok: bool, what: str) -> None:
        print(f"  [{'ok' if ok else 'FAIL'}] {what}")
        if not ok:
            self.failures.append(what)


def mesh_case(case: dict, gmsh: str, out: str) -> None:
    cmd = [gmsh, "-2", os.path.join(ROOT, "geometry", case["geo"])]
    for k, v in case["set"].items():
        cmd += ["-setnumber", k, str(v)]
    cmd += ["-format", "msh41", "-o", out]
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    errors = [l for l in (res.stdout + res.stderr).splitlines() if l.startswith("Error")]
    if res.returncode != 0 or errors or not os.path.exists(out):
        raise SystemExit(f"{' '.join(cmd)}: rc {res.returncode}\n" + "\n".join(errors))
    print(f"  meshed: {' '.join(cmd[1:])}")


def signed_volume(mesh: msh41.Mesh, conn: np.ndarray) -> float:
    x = mesh.coords(conn)
    # divergence theorem over the quads split into two triangles each
    v = 0.0
    for a, b, c in ((0, 1, 2), (0, 2, 3)):
        v += np.einsum("ij,ij->i", x[:, a], np.cross(x[:, b], x[:, c])).sum() / 6.0
    return float(v)


def check_mesh(c: Checker, case: dict, mesh: msh41.Mesh) -> None:
    for dim, key in ((2, "surfaces"), (1, "curves"), (0, "points")):
        found = mesh.group_names(dim)
        c.check(sorted(found) == sorted(case[key]), f"dim-{dim} groups {found} == {sorted(case[key])}")
    problems = msh41.quad_problems(mesh)
    for p in problems[:10]:
        print("    " + p)
    nq = sum(len(b.tags) for b in mesh.blocks if b.dim == 2)
    c.check(not problems, f"{nq} surface elements, all quads, none degenerate ({len(problems)} problems)")
    for name in case["surfaces"]:
        conn = mesh.group_conn(2, name)
        topo = msh41.surface_topology(conn)
        c.check(topo["nonmanifold"] == 0 and topo["misoriented"] == 0,
                f"'{name}': {len(conn)} quads, manifold, consistently oriented {topo}")
        if case.get("closed"):
            c.check(topo["boundary"] == 0, f"'{name}' is closed ({topo['boundary']} boundary edges)")
        x = mesh.coords(conn)
        n = np.cross(x[:, 2] - x[:, 0], x[:, 3] - x[:, 1])
        if case.get("normals") == "out":
            vol = signed_volume(mesh, conn)
            c.check(vol > 0, f"'{name}': normals outward (enclosed volume {vol:.4g} mm^3)")
        if case.get("normals") in ("up", "down"):
            nz = n[:, 2].sum() / np.linalg.norm(n, axis=1).sum()
            if case["normals"] == "up":
                c.check(nz < 0, f"'{name}': normals upstream (mean n_z {nz:.3f} < 0)")
            else:
                c.check(nz > 0, f"'{name}': normals downstream (mean n_z {nz:.3f} > 0)")
    if "on_ellipsoid" in case:
        ax, ay, az = case["on_ellipsoid"]
        x = mesh.xyz
        q = (x[:, 0] / ax) ** 2 + (x[:, 1] / ay) ** 2 + (x[:, 2] / az) ** 2
        c.check(np.abs(q - 1).max() < 1e-6, f"nodes on the ellipsoid (max |q - 1| {np.abs(q - 1).max():.2e})")
    for name, xyz in case.get("papillary", {}).items():
        p = mesh.coords(mesh.group_conn(0, name)).reshape(-1, 3)
        c.check(len(p) == 1 and np.allclose(p[0], xyz), f"'{name}' at {p.tolist()} == {xyz}")
    for chord, target in case.get("chord_targets", {}).items():
        conn = mesh.group_conn(1, chord)
        p = mesh.coords(mesh.group_conn(0, target)).reshape(3)
        ends = np.unique(conn.ravel(), return_counts=True)
        end_nodes = ends[0][ends[1] == 1]
        d = np.linalg.norm(mesh.coords(end_nodes) - p, axis=1)
        c.check(len(end_nodes) == 2 and d.min() < 1e-9, f"'{chord}' is one path ending at '{target}'")
    for edge, surface in case.get("free_edge_covers", {}).items():
        def length(conn):
            x = mesh.coords(conn)
            return float(np.linalg.norm(x[:, 1] - x[:, 0], axis=1).sum())
        on_surface = set(mesh.group_conn(2, surface).ravel().tolist())
        annulus = mesh.group_conn(1, "annulus")
        own = annulus[[int(a) in on_surface and int(b) in on_surface for a, b in annulus]]
        l_edge, l_annulus = length(mesh.group_conn(1, edge)), length(own)
        c.check(l_edge >= l_annulus, f"'{edge}' {l_edge:.2f} mm >= the '{surface}' annulus {l_annulus:.2f} mm")
    if case.get("chords"):
        check_chords(c, case, mesh)
    if case.get("gap_pairs"):
        h = case["H"]
        for a, b in case["gap_pairs"]:
            pa = msh41.fibre_points(mesh, mesh.group_conn(2, a))
            pb = msh41.fibre_points(mesh, mesh.group_conn(2, b))
            d = msh41.min_distance(pa, pb)
            c.check(d >= case["gap"] * (1 - 1e-6) and d > 2 * h,
                    f"gap '{a}'-'{b}': {d:.4f} mm >= designed {case['gap']} mm and > 2 H = {2 * h:.4f} mm")


def check_chords(c: Checker, case: dict, mesh: msh41.Mesh) -> None:
    """Each chord: one connected path of line elements, from the annulus along leaflet
    element edges (shared by the two sections beside it) to the free edge, then free."""
    quad_edges = {}
    for name in case["surfaces"]:
        for r in mesh.group_conn(2, name):
            for k in range(4):
                e = tuple(sorted((int(r[k]), int(r[(k + 1) % 4]))))
                quad_edges[e] = quad_edges.get(e, 0) + 1
    annulus_nodes = set(mesh.group_conn(1, "annulus").ravel().tolist())
    for i in range(1, case["chords"] + 1):
        conn = mesh.group_conn(1, f"chord_{i}")
        nodes, counts = np.unique(conn.ravel(), return_counts=True)
        ends = nodes[counts == 1]
        on_leaflet = [quad_edges.get(tuple(sorted(map(int, e))), 0) for e in conn]
        inner = sum(1 for k in on_leaflet if k == 2)
        free = sum(1 for k in on_leaflet if k == 0)
        c.check(len(ends) == 2 and counts.max() <= 2 and inner + free == len(conn) and inner > 0 and free > 0
                and bool(set(ends.tolist()) & annulus_nodes),
                f"'chord_{i}': one path from the annulus, {inner} edges shared by two leaflet quads, "
                f"{free} free line elements")


def expected_tethers(case: dict, mesh: msh41.Mesh) -> int | None:
    """Design count of tethered network points: a midpoint per line element of a tethered
    curve, one point per tethered physical point; None when a surface is tethered whole."""
    mids = set()
    n = 0
    for g in case["tethered"]:
        if g.startswith("surface:"):
            return None
        if g in mesh.group_names(1):
            for e in mesh.group_conn(1, g):
                mids.add(tuple(sorted(map(int, e))))
        else:
            n += len(mesh.group_conn(0, g))
    return len(mids) + n


def check_fibregen(c: Checker, case: dict, mesh: msh41.Mesh, msh: str, fibregen: str, work: str) -> None:
    if "config" not in case:
        cfg = os.path.join(work, "config.json")
        with open(cfg, "w") as f:
            json.dump({"unit": "mm", "surfaces": {"*": {"E": 5.4e6, "thickness": 1.0e-4}}}, f)
    else:
        cfg = case["config"]
    out = os.path.join(work, "network.json")
    cmd = [fibregen, msh, "--config", cfg, "--output", out]
    if "H" in case:
        cmd += ["--grid-spacing", f"{case['H'] * 1e-3:.9g}"]
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    text = res.stdout + res.stderr
    warnings = [l for l in text.splitlines() if "warn" in l.lower() or "error" in l.lower()]
    print("    " + "\n    ".join(l for l in text.splitlines() if "gap" in l or "points," in l))
    c.check(res.returncode == 0 and os.path.exists(out), f"fibregen exit {res.returncode}: {' '.join(cmd[1:])}")
    c.check(not warnings, f"fibregen printed no warning/error ({warnings[:3]})")
    if res.returncode != 0 or not os.path.exists(out):
        return
    if "H" in case:
        gaps = [float(g) for g in re.findall(r"gap between regions .*?: ([0-9.eE+-]+) m", text)]
        c.check(len(gaps) == len(case.get("gap_pairs", [])) and all(g > 2 * case["H"] * 1e-3 for g in gaps),
                f"fibregen gap check: {gaps} m > 2 H = {2 * case['H'] * 1e-3:.4g} m")
    with open(out) as f:
        net = json.load(f)
    regions = sorted(r["name"] for r in net["regions"])
    c.check(regions == sorted(case["surfaces"]), f"network regions {regions}")
    chords = sorted(ch["name"] for ch in net.get("chords", []))
    want = sorted(f"chord_{i}" for i in range(1, case.get("chords", 0) + 1))
    c.check(chords == want, f"network chords {chords} == {want}")
    nt = len(net.get("tethers", []))
    exp = expected_tethers(case, mesh)
    if exp is None:
        exp = len(net["points"])
    c.check(nt == exp, f"tethered points {nt} == designed {exp}")
    if case.get("geo_direct"):
        # fibregen meshing the .geo itself (its own gmsh session) must accept it too
        direct = os.path.join(work, "network_geo.json")
        cmd = [fibregen, os.path.join(ROOT, "geometry", case["geo"]), "--config", cfg, "--output", direct]
        res = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        quads = re.findall(r"(\d+) quads", res.stdout + res.stderr)
        c.check(res.returncode == 0 and os.path.exists(direct),
                f"fibregen on the .geo itself: exit {res.returncode}, {quads[:1]} quads (script defaults)")
    if case.get("chords"):
        # chord points on the leaflet are the leaflet's own points (shared ids)
        elem_pts = {p for e in net["elements"] for p in e["points"]}
        for ch in net["chords"]:
            shared = sum(1 for p in ch["points"] if p in elem_pts)
            c.check(shared > 0, f"'{ch['name']}': {shared} of {len(ch['points'])} points shared with the leaflet")


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("case", choices=sorted(CASES))
    ap.add_argument("--gmsh", default="gmsh")
    ap.add_argument("--fibregen")
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    case = CASES[a.case]
    work = os.path.join(a.work, a.case)
    os.makedirs(work, exist_ok=True)
    msh = os.path.join(work, a.case + ".msh")
    print(f"{a.case}:")
    mesh_case(case, a.gmsh, msh)
    mesh = msh41.read_msh(msh)
    c = Checker(a.case)
    check_mesh(c, case, mesh)
    if a.fibregen:
        check_fibregen(c, case, mesh, msh, a.fibregen, work)
    if c.failures:
        print(f"{a.case}: {len(c.failures)} check(s) failed")
        return 1
    print(f"{a.case}: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
