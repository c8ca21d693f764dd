#!/usr/bin/python3
"""The aortic valve's free-edge centres against the closing pressure, 0 to 200 mmHg (issue 7,
the paper's Fig. 8), by the paper's static method.

Meshes geometry/aortic_valve.geo as examples/aortic/run.sh does for its static cases (mesh_size
0.5 mm, gap 1.5 mm, fibregen with examples/aortic/fibregen_valve.json: no bending), then runs
examples/aortic/scene_static_ib.json (mode static-ib: the valve in a viscous fluid at rest, the
pressure ramped over 10 ms, the run stopped when fluid and points are at rest) once per pressure,
each from the unloaded valve. For each run it reads the last frame and prints a markdown table:
the vertical (axial, z) displacement of the centre point of each leaflet's free edge (the free
edge's point nearest the valve axis: where the three leaflets meet), their mean, the largest
displacement of the valve, the time at rest, the steps and the wall time; with --figure, the
mean centre displacement against pressure as a PNG. docs/validation.md, "The aortic valve in mode
static-ib", holds a run. The paper's Fig. 8 is a plot without a table, so the comparison is by eye.

    bench/aortic_pressure_sweep.py [--tools build/tools] [--work /tmp/aortic_sweep]
        [--pressures 20 40 80 120 160 200] [--grid 64] [--threads 1] [--end S] [--figure PNG]
    bench/aortic_pressure_sweep.py --smoke --work DIR    (CI: one short run on 16^3)
"""
import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from mitral_opening import free_edge_points
from study_tools import PA_PER_MMHG, ROOT, read_frame, run, save_figure

AORTIC = ROOT / "examples" / "aortic"
STATIC_SPACING = 0.04 / 64  # the static box's grid spacing: fibregen's gap check (run.sh)


def build_network(tools: Path, work: Path) -> Path:
    msh, net = work / "valve_static.msh", work / "valve_static.json"
    if not net.exists():
        run(["gmsh", "-2", ROOT / "geometry" / "aortic_valve.geo", "-setnumber", "mesh_size", 0.5,
             "-setnumber", "gap", 1.5, "-format", "msh41", "-o", msh], work / "gmsh.log")
        run([tools / "fibregen", msh, "--config", AORTIC / "fibregen_valve.json", "--output", net,
             "--grid-spacing", STATIC_SPACING, "--quiet"], work / "fibregen.log")
    return net


def centre_points(net: dict) -> list[int]:
    """Per leaflet (region), its free-edge point nearest the valve axis (x = y = 0 in the
    network's frame)."""
    x0 = np.array(net["points"])
    free_edge, region = free_edge_points(net)
    r = np.hypot(x0[free_edge, 0], x0[free_edge, 1])
    return [int(free_edge[region[free_edge] == k][np.argmin(r[region[free_edge] == k])])
            for k in range(len(net["regions"]))]


def solve(tools: Path, work: Path, net_path: Path, mmhg: float, grid: int, threads: int, end: float | None) -> dict:
    scene = json.loads((AORTIC / "scene_static_ib.json").read_text())
    scene["description"] = f"aortic valve, {mmhg:g} mmHg closing pressure, mode static-ib (bench/aortic_pressure_sweep.py)"
    scene["structures"][0]["network"] = str(net_path)
    scene["fluid"]["grid"] = [grid] * 3
    if end is not None:
        scene["time"]["end"] = end
    for load in scene["loads"]:
        load["value"] = mmhg * PA_PER_MMHG
    tag = f"p{mmhg:g}_grid{grid}"
    (work / f"{tag}.json").write_text(json.dumps(scene, indent=1))
    results = work / tag
    cmd = [str(c) for c in (tools / "ibsolve", work / f"{tag}.json", "--output", results, "--threads", threads, "-q")]
    t0 = time.monotonic()
    with open(work / f"{tag}.log", "w") as log:
        code = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT).returncode
    wall = time.monotonic() - t0
    rj = json.loads((results / "run.json").read_text()) if (results / "run.json").exists() else {}
    # exit 1 with a complete run.json and static_ib not converged: not at rest by time.end (a row
    # of the table, not an error of the script)
    if code != 0 and not ("static_ib" in rj and not rj["static_ib"].get("converged", True)):
        sys.exit(f"aortic_pressure_sweep.py: {' '.join(cmd)} failed (exit {code}); see {work / f'{tag}.log'}")
    _, x = read_frame(sorted((results / "frames").glob("frame_*.bin"))[-1])
    return {"run": rj, "x": x, "wall": wall}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tools", default=ROOT / "build" / "tools", type=Path)
    ap.add_argument("--work", default=Path("/tmp/aortic_sweep"), type=Path)
    ap.add_argument("--pressures", nargs="+", type=float, default=[20, 40, 80, 120, 160, 200], help="[mmHg]")
    ap.add_argument("--grid", type=int, default=64, help="cells along each side of the 40 mm box (default 64)")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--end", type=float, help="[s] the longest each run may take to come to rest (default: the scene's)")
    ap.add_argument("--smoke", action="store_true",
                    help="CI: one pressure on a 16^3 grid to 0.02 s; checks that the centres moved down and finitely")
    ap.add_argument("--figure", type=Path, help="write the displacement-pressure plot here (PNG)")
    a = ap.parse_args()
    if a.smoke:
        a.grid, a.pressures, a.end = 16, [120.0], 0.02
    a.work.mkdir(parents=True, exist_ok=True)
    tools = a.tools.resolve()
    net_path = build_network(tools, a.work)
    net = json.loads(net_path.read_text())
    x0 = np.array(net["points"])
    centres = centre_points(net)
    offset = np.array(json.loads((AORTIC / "scene_static_ib.json").read_text())["structures"][0]["translate"])
    print(f"`bench/aortic_pressure_sweep.py --grid {a.grid} --pressures {' '.join(f'{p:g}' for p in a.pressures)}`, "
          f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {len(x0)} points, free-edge centres {centres}, "
          f"{a.threads} thread(s)\n")
    print("| pressure [mmHg] | centre z-displacement, leaflets 1 / 2 / 3 [mm] | mean [mm] | largest \\|u\\| [mm] "
          "| at rest at t [s] | steps | wall [s] |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    rows = [(0.0, 0.0)]
    for mmhg in a.pressures:
        r = solve(tools, a.work, net_path, mmhg, a.grid, a.threads, a.end)
        x = r["x"][: len(x0)] - offset
        dz = 1e3 * (x[centres, 2] - x0[centres, 2])
        sib = r["run"].get("static_ib", {})
        rest = f"{sib['time']:.3f}" if sib.get("converged") else f"not at rest by {r['run']['time']:.3g}"
        largest = 1e3 * np.linalg.norm(x - x0, axis=1).max()
        print(f"| {mmhg:g} | {' / '.join(f'{d:.3f}' for d in dz)} | {dz.mean():.3f} | {largest:.3f} | {rest} | "
              f"{r['run']['steps']} | {r['wall']:.0f} |", flush=True)
        rows.append((mmhg, -dz.mean()))
        if a.smoke and not (np.all(np.isfinite(dz)) and np.all(dz < -1e-3)):
            sys.exit(f"aortic_pressure_sweep.py --smoke: the free-edge centres moved {dz} mm; expected down (< -0.001 mm)")
    if a.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        p, d = np.array(rows).T
        fig, ax = plt.subplots(figsize=(5, 3.6))
        ax.plot(p, d, "o-", label=f"ours, mode static-ib, {a.grid}³")
        ax.set_xlabel("closing pressure [mmHg]")
        ax.set_ylabel("free-edge centre, downward displacement [mm]")
        ax.set_title("aortic valve (cf. the paper's Fig. 8)")
        ax.grid(True, alpha=0.3)
        ax.legend()
        print("\n" + save_figure(fig, a.figure, a.figure.parent.name, "aortic free-edge centre against pressure"))


if __name__ == "__main__":
    main()
