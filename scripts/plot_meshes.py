#!/usr/bin/python3
"""Pictures of the valve meshes for docs/img/: leaflet quads, chordae, tethered points.

Meshes geometry/<valve>.geo with the gmsh CLI (or reads a given .msh 4.1) and draws, for
each valve, a perspective view and a view along the axis. Chords (physical curves
"chord_*") are drawn in red, the tethered fibre points (midpoints of the mesh edges on
the tethered curves, which become tethered network points in fibregen, and the tethered
physical points) as black dots, papillary points as large markers.

Needs Debian's numpy + matplotlib:  /usr/bin/python3 scripts/plot_meshes.py [--out DIR]
"""
from __future__ import annotations

import argparse
import fnmatch
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "geometry"))
import msh41  # noqa: E402

VALVES = {
    "aortic_valve": {
        "geo": "aortic_valve.geo", "args": ["-setnumber", "mesh_size", "0.8"],
        "surfaces": "leaflet_*", "chords": "chord_*", "tethers": ["frame"],
        "title": "Trileaflet aortic valve (geometry/aortic_valve.geo)",
    },
    "mitral_valve": {
        "geo": "mitral_valve.geo", "args": ["-setnumber", "mesh_size", "0.8"],
        "surfaces": "*", "chords": "chord_*", "tethers": ["annulus", "posts", "papillary_*"],
        "title": "Chorded bileaflet mitral valve (geometry/mitral_valve.geo)",
    },
    # the dynamic set-up (Section 2.5.2, Fig. 4): valve, housing and the back half of the tube
    "aortic_in_tube": {
        "geo": "aortic_valve.geo", "args": ["-setnumber", "mesh_size", "1.0", "-setnumber", "gap", "2.5"],
        "surfaces": "leaflet_*", "chords": "chord_*", "tethers": ["frame"],
        "parts": [("aortic_housing.geo", ["-setnumber", "mesh_size", "2.5", "-setnumber", "gap", "2.5"]),
                  ("tube.geo", ["-setnumber", "mesh_size", "5"])],
        "title": "Aortic valve in its housing and the 160 mm tube (back half shown)",
    },
    "mitral_in_tube": {
        "geo": "mitral_valve.geo", "args": ["-setnumber", "mesh_size", "1.0", "-setnumber", "gap", "2.5"],
        "surfaces": "*", "chords": "chord_*", "tethers": ["annulus", "posts", "papillary_*"],
        "parts": [("mitral_housing.geo", ["-setnumber", "mesh_size", "2.5", "-setnumber", "gap", "2.5"]),
                  ("tube.geo", ["-setnumber", "mesh_size", "5"])],
        "title": "Mitral valve in its D-shaped housing and the 160 mm tube (back half shown)",
    },
}
COLOURS = ["#9ecae1", "#fdae6b", "#a1d99b", "#bcbddc", "#fdd0a2", "#c7e9c0"]


def mesh_geo(geo: str, args: list, out: str) -> None:
    cmd = ["gmsh", "-2", geo, *args, "-format", "msh41", "-o", out]
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0 or not os.path.exists(out):
        raise SystemExit(f"plot_meshes: {' '.join(cmd)} failed:\n{res.stdout}\n{res.stderr}")


def groups(mesh: msh41.Mesh, dim: int, pattern: str) -> list:
    return [n for n in mesh.group_names(dim) if fnmatch.fnmatchcase(n, pattern)]


def draw(mesh: msh41.Mesh, spec: dict, path: str, parts: list | None = None) -> dict:
    """parts: further meshes drawn in grey (housing, tube); of the tube only the elements
    with centroid y >= 0 are drawn, so that the valve stays visible."""
    fig = plt.figure(figsize=(10, 8.5) if parts else (13, 6.2))
    v2 = (0, -90) if parts else (90, -90)      # side view for the set-up, else along the axis
    views = [(fig.add_subplot(1, 2, 1, projection="3d"), 28, -60),
             (fig.add_subplot(1, 2, 2, projection="3d"), *v2)]
    surf_names = [n for n in groups(mesh, 2, spec["surfaces"])]
    chord_names = groups(mesh, 1, spec["chords"])
    teth_pts = []
    for pat in spec["tethers"]:
        for name in groups(mesh, 1, pat):
            c = mesh.group_conn(1, name)
            teth_pts.append(mesh.coords(c).mean(axis=1))
        for name in groups(mesh, 0, pat):
            teth_pts.append(mesh.coords(mesh.group_conn(0, name)).reshape(-1, 3))
    teth = np.vstack(teth_pts) if teth_pts else np.zeros((0, 3))
    pap = [mesh.coords(mesh.group_conn(0, n)).reshape(-1, 3) for n in groups(mesh, 0, "papillary_*")]
    allx = [mesh.coords(mesh.group_conn(2, n)).reshape(-1, 3) for n in surf_names]
    allx += [mesh.coords(mesh.group_conn(1, n)).reshape(-1, 3) for n in chord_names]
    part_quads = []
    for part in parts or []:
        for name in part.group_names(2):
            x = part.coords(part.group_conn(2, name))
            if name == "tube":
                x = x[x.mean(axis=1)[:, 1] >= 0]
            part_quads.append(x)
            allx.append(x.reshape(-1, 3))
    allx = np.vstack(allx)
    lo, hi = allx.min(axis=0), allx.max(axis=0)
    centre, span = 0.5 * (lo + hi), 0.55 * (hi - lo).max()
    nquads = 0
    for ax, elev, azim in views:
        for i, name in enumerate(surf_names):
            x = mesh.coords(mesh.group_conn(2, name))
            nquads += len(x) if ax is views[0][0] else 0
            ax.add_collection3d(Poly3DCollection(x, facecolor=COLOURS[i % len(COLOURS)],
                                                 edgecolor="#444444", linewidths=0.25, alpha=0.9))
        for x in part_quads:
            ax.add_collection3d(Poly3DCollection(x, facecolor="#dddddd", edgecolor="#999999",
                                                 linewidths=0.15, alpha=0.35))
        for name in chord_names:
            x = mesh.coords(mesh.group_conn(1, name))
            ax.add_collection3d(Line3DCollection(x, colors="#d62728", linewidths=1.8))
        if len(teth):
            ax.scatter(teth[:, 0], teth[:, 1], teth[:, 2], s=2.5, c="k", depthshade=False)
        for p in pap:
            ax.scatter(p[:, 0], p[:, 1], p[:, 2], s=60, c="#d62728", marker="^", depthshade=False)
        if parts:   # true proportions of the long tube
            half = 0.5 * (hi - lo)
            for d, setlim in enumerate((ax.set_xlim, ax.set_ylim, ax.set_zlim)):
                setlim(centre[d] - half[d], centre[d] + half[d])
            ax.set_box_aspect(tuple(hi - lo))
        else:
            ax.set_xlim(centre[0] - span, centre[0] + span)
            ax.set_ylim(centre[1] - span, centre[1] + span)
            ax.set_zlim(centre[2] - span, centre[2] + span)
            ax.set_box_aspect((1, 1, 1))
        ax.view_init(elev=elev, azim=azim)
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("y [mm]")
        ax.set_zlabel("z [mm]")
    views[0][0].set_title("perspective (flow +z)")
    views[1][0].set_title("side view (from -y)" if parts else "view along the axis, from downstream")
    fig.suptitle(f"{spec['title']}:\n{nquads} quads, {len(chord_names)} chords (red), "
                 f"{len(teth)} tethered fibre points (black), {len(pap)} papillary points",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return {"quads": nquads, "chords": len(chord_names), "tethered": len(teth)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "img"), help="output folder")
    ap.add_argument("--msh", nargs=2, action="append", metavar=("VALVE", "MESH"),
                    help="use this .msh 4.1 for VALVE (aortic_valve or mitral_valve)")
    ap.add_argument("valves", nargs="*", help=f"which pictures (default: all of {', '.join(VALVES)})")
    a = ap.parse_args()
    given = dict(a.msh or [])
    for name in a.valves:
        if name not in VALVES:
            ap.error(f"unknown picture {name!r}: choose from {', '.join(VALVES)}")
    a.valves = a.valves or list(VALVES)
    os.makedirs(a.out, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        for name in a.valves:
            spec = VALVES[name]
            msh = given.get(name)
            if msh is None:
                msh = os.path.join(tmp, name + ".msh")
                mesh_geo(os.path.join(ROOT, "geometry", spec["geo"]), spec["args"], msh)
            parts = []
            for k, (geo, args) in enumerate(spec.get("parts", [])):
                pm = os.path.join(tmp, f"{name}_part{k}.msh")
                mesh_geo(os.path.join(ROOT, "geometry", geo), args, pm)
                parts.append(msh41.read_msh(pm))
            png = os.path.join(a.out, name + ".png")
            info = draw(msh41.read_msh(msh), spec, png, parts)
            print(f"{png}: {info}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
