#!/usr/bin/python3
"""Why does a mitral valve open or not? Reads one ibsolve run of a valve in the tube.

  bench/mitral_opening.py NETWORK RUN_DIR [--every K] [--translate X Y Z]

NETWORK is the valve's network file (structure 0 of the scene), RUN_DIR the results folder.
Prints, per K-th frame: the pressure drop and the orifice-area gain from probes.csv (probes
`dp_valve`, `orifice_area`, `flow` when present), and per leaflet the mean displacement of
its free-edge points (y: towards the leaflet's annulus side is opening), the position of the
free edge's centre point (x = 0; in the network's frame, where the D's straight side is at
y = -4 b / (3 pi) and its arc's apex at y = b - 4 b / (3 pi)), the mean and 90th
percentile strain of its circumferential and radial fibres (Eq. 6's two fibres per element,
told apart by their angle with the circumferential direction around the D's centroid), and
the tension of each chord's free segment at the papillary point.
A leaflet that opens by swinging about its annulus keeps its circumferential fibres at
their length; one that can only open by stretching them shows circumferential strain
growing with the load while the radial strain stays small (docs/validation.md, "Why the
flow-4 mitral valve does not open").
"""
from __future__ import annotations

import argparse
import csv
import glob
import json
import os

import numpy as np

from study_tools import PA_PER_MMHG, read_frame


def fibre_lengths(x: np.ndarray, elements: np.ndarray) -> np.ndarray:
    """Eq. 6: fibre a = a1-c-a3 (points 0, 4, 1), fibre b = b1-c-b3 (points 2, 4, 3)."""
    c = x[elements[:, 4]]
    a = np.linalg.norm(x[elements[:, 0]] - c, axis=1) + np.linalg.norm(x[elements[:, 1]] - c, axis=1)
    b = np.linalg.norm(x[elements[:, 2]] - c, axis=1) + np.linalg.norm(x[elements[:, 3]] - c, axis=1)
    return np.c_[a, b]


def fibre_strains(x0: np.ndarray, x: np.ndarray, elements: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per element: the strain of its circumferential and of its radial fibre (told apart by
    the angle of fibre a with the circumferential direction around the D's centroid, the
    network's origin, axis z), from reference points x0 to current points x."""
    c = x0[elements[:, 4]]
    tangent = np.c_[-c[:, 1], c[:, 0], np.zeros(len(c))]
    tangent /= np.linalg.norm(tangent, axis=1)[:, None]

    def along(i, j):
        d = x0[elements[:, j]] - x0[elements[:, i]]
        return np.abs((d / np.linalg.norm(d, axis=1)[:, None] * tangent).sum(axis=1))
    a_is_circ = along(0, 1) > along(2, 3)
    strain = fibre_lengths(x, elements) / fibre_lengths(x0, elements) - 1
    return np.where(a_is_circ, strain[:, 0], strain[:, 1]), np.where(a_is_circ, strain[:, 1], strain[:, 0])


def free_edge_points(net: dict) -> tuple[np.ndarray, np.ndarray]:
    """The free-edge points of a valve network (element edge midpoints used by one element, not
    tethered, not chord points) and every point's region index (-1: no element's)."""
    elements = np.array([e["points"] for e in net["elements"]])
    n = len(net["points"])
    uses = np.bincount(elements[:, :4].ravel(), minlength=n)
    tethered = {int(t[0]) for t in net.get("tethers", [])}
    chord_points = {p for c in net.get("chords", []) for p in c["points"]}
    point_region = np.full(n, -1)
    for r, e in zip((e["region"] for e in net["elements"]), elements):
        point_region[e] = r
    free_edge = np.array([p for p in range(n) if uses[p] == 1 and p not in tethered and p not in chord_points])
    return free_edge, point_region


def chord_tensions(net: dict, x: np.ndarray) -> list[float]:
    """Tension [N] of each chord's first segment (its free end at the papillary point), in the
    network's chord order (mitral_valve.geo: anterior chords first, then posterior)."""
    segments = np.array(net["segments"])
    return [k * (np.linalg.norm(x[int(i)] - x[int(j)]) - rest)
            for i, j, k, rest in (segments[ch["segments"][0]] for ch in net.get("chords", []))]


def centre_point(free_edge: np.ndarray, x0: np.ndarray) -> int:
    """The free-edge point nearest the plane x = 0 of the network's frame."""
    return int(free_edge[np.argmin(np.abs(x0[free_edge, 0]))])


def open_area(x: np.ndarray, elements: np.ndarray, a: float, b: float, step: float = 2.5e-4) -> float:
    """Area [m^2] of the D (straight side y = y_s, half-ellipse x = a cos t, y = y_s + b sin t,
    y_s = -4 b / (3 pi), the network's frame) that no leaflet element covers, projected along
    z: the orifice a static run opens, sampled on a square lattice of the given step."""
    ys = -4.0 * b / (3.0 * np.pi)
    gx, gy = np.meshgrid(np.arange(-a, a, step) + step / 2, np.arange(ys, ys + b, step) + step / 2)
    inside = (gx / a) ** 2 + ((gy - ys) / b) ** 2 < 1.0
    px, py = gx[inside], gy[inside]
    covered = np.zeros(px.size, dtype=bool)
    # the quads' corners rebuilt from their fibre points (Eqs. 7-8: N1 = a1 + b1 - c, ...)
    a1, a3, b1, b3, c = (x[elements[:, i], :2] for i in range(5))
    corners = np.stack([a1 + b1 - c, a1 + b3 - c, a3 + b3 - c, a3 + b1 - c], axis=1)
    for q in corners:  # each quad N1 N2 N3 N4 as the triangles N1 N2 N3 and N1 N3 N4
        for tri in ((0, 1, 2), (0, 2, 3)):
            (x0, y0), (x1, y1), (x2, y2) = q[list(tri)]
            sel = ((px >= min(x0, x1, x2)) & (px <= max(x0, x1, x2)) &
                   (py >= min(y0, y1, y2)) & (py <= max(y0, y1, y2)))
            if not sel.any():
                continue
            det = (y1 - y2) * (x0 - x2) + (x2 - x1) * (y0 - y2)
            if det == 0.0:
                continue
            l0 = ((y1 - y2) * (px[sel] - x2) + (x2 - x1) * (py[sel] - y2)) / det
            l1 = ((y2 - y0) * (px[sel] - x2) + (x0 - x2) * (py[sel] - y2)) / det
            covered[np.flatnonzero(sel)[(l0 >= 0) & (l1 >= 0) & (l0 + l1 <= 1)]] = True
    return float((~covered).sum()) * step * step


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("network")
    ap.add_argument("run")
    ap.add_argument("--every", type=int, default=5, help="every K-th frame (5)")
    ap.add_argument("--d-shape", type=float, nargs=2, default=None, metavar=("A", "B"),
                    help="half-width a and depth b of the valve's D [m] (mitral_valve.geo: 0.013 "
                         "0.019): also print the D's projected open area")
    ap.add_argument("--translate", type=float, nargs=3, default=None,
                    help="the scene's translate of the valve (default: from RUN/run.json)")
    a = ap.parse_args()

    net = json.load(open(a.network))
    x0 = np.array(net["points"])
    n = len(x0)
    elements = np.array([e["points"] for e in net["elements"]])
    region = np.array([e["region"] for e in net["elements"]])
    names = [r["name"] for r in net["regions"]]
    shift = np.array(a.translate) if a.translate else np.array(
        json.load(open(os.path.join(a.run, "run.json")))["scene"]["structures"][0].get("translate", [0, 0, 0]))

    free_edge, point_region = free_edge_points(net)


    probes, area0 = {}, None
    path = os.path.join(a.run, "probes.csv")
    if os.path.exists(path):  # a static run has no probe rows
        rows = list(csv.DictReader(open(path)))
        if rows and "orifice_area" in rows[0]:
            area0 = float(rows[0]["orifice_area"])
        for r in rows:
            probes[round(float(r["time"]), 6)] = r

    frames = sorted(glob.glob(os.path.join(a.run, "frames", "*.bin")))
    for f in frames[::a.every] + ([frames[-1]] if (len(frames) - 1) % a.every else []):
        t, x = read_frame(f)
        x = x[:n]
        x = x - shift
        line = [f"t={t:.3f}"]
        p = probes.get(round(t, 6))
        if p and "dp_valve" in p:
            line.append(f"dp {float(p['dp_valve']) / PA_PER_MMHG:5.1f} mmHg")
        if p and area0 is not None:
            line.append(f"area +{(float(p['orifice_area']) - area0) * 1e6:4.0f} mm2")
        if p and "flow" in p:
            line.append(f"Q {float(p['flow']) * 6e4:4.1f} L/min")
        circ, radial = fibre_strains(x0, x, elements)
        for r, name in enumerate(names):
            fe = free_edge[point_region[free_edge] == r]
            d = (x[fe] - x0[fe]) * 1e3
            m = region == r
            c = centre_point(fe, x0)
            line.append(f"{name}: free edge dy {d[:, 1].mean():5.2f} dz {d[:, 2].mean():5.2f} mm, "
                        f"centre y {x[c, 1] * 1e3:5.1f} z {x[c, 2] * 1e3:4.1f} mm, "
                        f"circ. strain {circ[m].mean():.3f} (p90 {np.percentile(circ[m], 90):.3f}), "
                        f"radial {radial[m].mean():.3f} (p90 {np.percentile(radial[m], 90):.3f})")
        if a.d_shape:
            line.append(f"open area of the D {open_area(x, elements, *a.d_shape) * 1e6:5.1f} mm2")
        if net.get("chords"):
            tension = chord_tensions(net, x)
            line.append("chord tension [N] " + " ".join(f"{v:.3f}" for v in tension))
        print(" | ".join(line))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
