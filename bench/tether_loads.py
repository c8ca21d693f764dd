#!/usr/bin/python3
"""The load each structure's tethers carry, cycle by cycle, from a dynamic run's frames;
with --drift, where each region of the structures moves from cycle to cycle.

For every structure of the run (run.json's list) with tethers, the cycle-mean over the
cycle's frames of the tethers' total force on it, -sum k (X - anchor) [N] (x, y, z in box
coordinates), and the sum over the structures. docs/stability.md, "What the tethers carry",
reads these: the sum is the hydrodynamic load the tethers hold, each structure's share how it
is split. Held points (structures[i].hold) sit on their anchors, so their tethers show 0 (their
load goes to the ground through direct forcing, not through a spring).

    bench/tether_loads.py RESULTS [--period 0.75] [--cycles 1,2,5] [--drift]

--drift: per region (the elements' regions and the chords of each network) the mean
displacement of its points' cycle-mean positions against those of the first cycle listed [um].

Networks must be .json (the file each structure of run.json names).
"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np

from study_tools import read_frame


def tether_groups(run: dict) -> dict:
    """name -> (frame indices, anchors N x 3 in box coordinates, stiffness N) per structure."""
    groups = {}
    for s in run["structures"]:
        path = Path(s["network"])
        if path.suffix != ".json":
            sys.exit(f"tether_loads.py: {path}: only .json networks are read")
        net = json.loads(path.read_text())
        if not net["tethers"]:
            continue
        T = np.array(net["tethers"], dtype=float)
        # run.json has the placement since 2026-12-20; older runs: the scene's translate alone
        scene = next((x for x in run["scene"]["structures"] if x["network"] == s["network"]), {})
        R = np.array(s.get("rotation", np.eye(3)), dtype=float)
        t = np.array(s.get("translate", scene.get("translate", [0.0, 0.0, 0.0])), dtype=float)
        groups[path.stem] = (s["first_point"] + T[:, 0].astype(int), T[:, 1:4] @ R.T + t, T[:, 4])
    return groups


def region_points(run: dict) -> dict:
    """'network/region' -> frame indices of its points (elements' regions, and the chords)."""
    out = {}
    for s in run["structures"]:
        net = json.loads(Path(s["network"]).read_text())
        stem, f0 = Path(s["network"]).stem, s["first_point"]
        for ri, r in enumerate(net["regions"]):
            pts = sorted({p for e in net["elements"] if e["region"] == ri for p in e["points"]})
            if pts:
                out[f"{stem}/{r['name']}"] = f0 + np.array(pts)
        chord_points = sorted({p for c in net["chords"] for p in c["points"]})
        if chord_points:
            out[f"{stem}/chords"] = f0 + np.array(chord_points)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", help="a dynamic run's results folder (run.json, frames/)")
    ap.add_argument("--period", type=float, default=0.75, help="cycle length [s] (default 0.75)")
    ap.add_argument("--cycles", help="comma-separated cycle numbers (default: every complete cycle)")
    ap.add_argument("--drift", action="store_true", help="also the regions' drift against the first cycle listed")
    a = ap.parse_args()
    res = Path(a.results)
    try:
        run = json.loads((res / "run.json").read_text())
    except (OSError, ValueError) as e:
        sys.exit(f"tether_loads.py: {res / 'run.json'}: {e}")
    frames = [read_frame(f) for f in sorted((res / "frames").glob("frame_*.bin"))]
    if not frames:
        sys.exit(f"tether_loads.py: {res / 'frames'}: no frames")
    groups = tether_groups(run)
    last = int(np.floor(frames[-1][0] / a.period + 1e-9))
    cycles = [int(c) for c in a.cycles.split(",")] if a.cycles else list(range(1, last + 1))
    regions = region_points(run) if a.drift else {}
    first_mean = None
    for c in cycles:
        Xs = [X for t, X in frames if (c - 1) * a.period < t <= c * a.period + 1e-9]
        if not Xs:
            sys.exit(f"tether_loads.py: no frames in cycle {c} (the run ends at t = {frames[-1][0]:.4g} s)")
        if regions:
            mean = np.mean(Xs, axis=0)
            if first_mean is None:
                first_mean = mean
            else:
                d = (mean - first_mean) * 1e6
                print(f"cycle {c:2d} against cycle {cycles[0]}: mean drift [um] " + ", ".join(
                    f"{n} ({d[i, 0].mean():.0f}, {d[i, 1].mean():.0f}, {d[i, 2].mean():.0f})" for n, i in regions.items()))
        total = np.zeros(3)
        parts = []
        for name, (idx, anchors, k) in groups.items():
            F = -np.mean([(k[:, None] * (X[idx] - anchors)).sum(axis=0) for X in Xs], axis=0)
            total += F
            parts.append(f"{name} ({F[0]:.2f}, {F[1]:.2f}, {F[2]:.2f})")
        print(f"cycle {c:2d} ({len(Xs)} frames): tethers' mean force [N] on " + ", ".join(parts) +
              f"; sum ({total[0]:.2f}, {total[1]:.2f}, {total[2]:.2f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
