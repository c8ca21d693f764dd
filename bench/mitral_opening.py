#!/usr/bin/python3
"""Why does a mitral valve open or not? Reads one ibsolve run of a valve in the tube.

  bench/mitral_opening.py NETWORK RUN_DIR [--every K] [--translate X Y Z]

NETWORK is the valve's network file (structure 0 of the scene), RUN_DIR the results folder.
Prints, per K-th frame: the pressure drop and the orifice-area gain from probes.csv (probes
`dp_valve`, `orifice_area`, `flow` when present), and per leaflet the mean displacement of
its free-edge points (y: towards the leaflet's annulus side is opening), the mean and 90th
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

from study_tools import read_frame


def fibre_lengths(x: np.ndarray, elements: np.ndarray) -> np.ndarray:
    """Eq. 6: fibre a = a1-c-a3 (points 0, 4, 1), fibre b = b1-c-b3 (points 2, 4, 3)."""
    c = x[elements[:, 4]]
    a = np.linalg.norm(x[elements[:, 0]] - c, axis=1) + np.linalg.norm(x[elements[:, 1]] - c, axis=1)
    b = np.linalg.norm(x[elements[:, 2]] - c, axis=1) + np.linalg.norm(x[elements[:, 3]] - c, axis=1)
    return np.c_[a, b]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("network")
    ap.add_argument("run")
    ap.add_argument("--every", type=int, default=5, help="every K-th frame (5)")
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

    # free-edge points: element edge midpoints used by one element, not tethered, not chord points
    uses = np.bincount(elements[:, :4].ravel(), minlength=n)
    tethered = {int(t[0]) for t in net.get("tethers", [])}
    chord_points = {p for c in net.get("chords", []) for p in c["points"]}
    point_region = np.full(n, -1)
    for r, e in zip(region, elements):
        point_region[e] = r
    free_edge = np.array([p for p in range(n) if uses[p] == 1 and p not in tethered and p not in chord_points])

    # circumferential direction around the D's centroid (the network's origin, axis z)
    c = x0[elements[:, 4]]
    tangent = np.c_[-c[:, 1], c[:, 0], np.zeros(len(c))]
    tangent /= np.linalg.norm(tangent, axis=1)[:, None]
    def along(i, j):
        d = x0[elements[:, j]] - x0[elements[:, i]]
        return np.abs((d / np.linalg.norm(d, axis=1)[:, None] * tangent).sum(axis=1))
    a_is_circ = along(0, 1) > along(2, 3)
    l0 = fibre_lengths(x0, elements)

    segments = np.array(net["segments"])
    chord_first = [segments[ch["segments"][0]] for ch in net.get("chords", [])]

    probes = {}
    path = os.path.join(a.run, "probes.csv")
    if os.path.exists(path):
        rows = list(csv.DictReader(open(path)))
        area0 = float(rows[0]["orifice_area"]) if "orifice_area" in rows[0] else None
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
            line.append(f"dp {float(p['dp_valve']) / 133.322:5.1f} mmHg")
        if p and area0 is not None:
            line.append(f"area +{(float(p['orifice_area']) - area0) * 1e6:4.0f} mm2")
        if p and "flow" in p:
            line.append(f"Q {float(p['flow']) * 6e4:4.1f} L/min")
        strain = fibre_lengths(x, elements) / l0 - 1
        circ = np.where(a_is_circ, strain[:, 0], strain[:, 1])
        radial = np.where(a_is_circ, strain[:, 1], strain[:, 0])
        for r, name in enumerate(names):
            fe = free_edge[point_region[free_edge] == r]
            d = (x[fe] - x0[fe]) * 1e3
            m = region == r
            line.append(f"{name}: free edge dy {d[:, 1].mean():5.2f} dz {d[:, 2].mean():5.2f} mm, "
                        f"circ. strain {circ[m].mean():.3f} (p90 {np.percentile(circ[m], 90):.3f}), "
                        f"radial {radial[m].mean():.3f} (p90 {np.percentile(radial[m], 90):.3f})")
        if chord_first:
            tension = [k * (np.linalg.norm(x[int(i)] - x[int(j)]) - rest) for i, j, k, rest in chord_first]
            line.append("chord tension [N] " + " ".join(f"{v:.3f}" for v in tension))
        print(" | ".join(line))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
