#!/usr/bin/python3
"""Grid-orientation sensitivity of the mitral valve (issue 9), through the tools.

The paper (Section 3.1) saw a small break of symmetry in its IB static valve: one leaflet
does not share the others' relation to the cubic fluid grid, and "it is always the position,
rather than a particular leaflet, that undergoes the greatest deformation"; finer grids
shrink the effect. This script rotates the mitral valve about the z axis (the valve's axis;
the network is built around the origin, so the scene's `rotate` turns it in place before the
`translate`) by several angles and measures how the results move:

  ib      the quick scene (examples/mitral/scene_quick.json: the valve alone in a 44 mm box
          of water, 2 kPa closing pressure ramped over 1 ms), run for --end seconds with
          "dt": "auto", at each grid of --grids (same box). The fluid lives on the grid, so
          the rotation changes the discretisation.
  static  (unless --no-static) the structure-only static closure (scene_static.json, 16 kPa,
          PTC with tension-only springs) at --static-angles: it has no grid, so it is the
          control: the answer should not depend on the angle beyond round-off (and the
          non-uniqueness of slack-fibre equilibria).

Displacement and strain do not change under a rotation, so they are compared as they are;
positions are rotated back into the valve's frame before they are compared. Per run: the
largest point displacement and the largest first principal strain of each leaflet, of each
mirror half (the valve is symmetric about x = 0 in its own frame: x < 0 "left", x > 0
"right"), at the end of the run and (displacement, strain) at their peak over the frames.

    bench/orientation_study.py                     grids 48 64, angles 0 45 22.5 11.25 33.75, and the
                                                   static control at 0 and 45 (~9 min of one core)
    bench/orientation_study.py --grids 32 48 64 96 --reuse
                                                   the report in docs: adds 32^3 and 96^3 (~8.5 min
                                                   a run at 96^3), keeping the runs done
    ... --reuse                                    post-process again, keeping the solves

The report (docs/orientation-study.md by default) is rewritten after every run, so an
interrupted study still leaves the tables of the runs it finished.
"""
import argparse
import csv
import json
import math
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from study_tools import read_frame, run

ROOT = Path(__file__).resolve().parent.parent
MITRAL = ROOT / "examples" / "mitral"
HALF_EPS = 1e-9  # points on the mirror plane x = 0 belong to neither half



def rot_z(deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def scene(template, network, out, angle, grid=None, time_overrides=None):
    s = json.loads(template.read_text())
    st = s["structures"][0]
    st["network"] = str(network)
    st["rotate"] = {"axis": [0, 0, 1], "angle_deg": angle}
    if grid:
        s["fluid"]["grid"] = [grid, grid, grid]
    if time_overrides:
        s["time"].update(time_overrides)
    s.pop("snapshots", None)  # the study reads frames only
    out.write_text(json.dumps(s, indent=2))
    return s



def mirror_map(x):
    """Index of the nearest point to each point's mirror image (x -> -x), and the largest distance."""
    m = x * np.array([-1.0, 1.0, 1.0])
    idx, dist = np.empty(len(x), int), np.empty(len(x))
    for i in range(0, len(x), 1000):
        d2 = ((m[i:i + 1000, None, :] - x[None, :, :]) ** 2).sum(axis=-1)
        idx[i:i + 1000] = d2.argmin(axis=1)
        dist[i:i + 1000] = np.sqrt(d2.min(axis=1))
    return idx, float(dist.max())


class Valve:
    """The network's points and elements, in the valve's own frame, grouped by leaflet and half."""

    def __init__(self, net_file):
        net = json.loads(net_file.read_text())
        self.points = np.array(net["points"], dtype=float)
        self.regions = [r["name"] for r in net["regions"]]
        n = len(self.points)
        self.point_region = np.full(n, -1)  # -1: chord points (in no element)
        self.element_region = np.array([e["region"] for e in net["elements"]])
        centres = []
        for e in net["elements"]:
            self.point_region[e["points"]] = e["region"]
            centres.append(self.points[e["points"]].mean(axis=0))
        self.element_centre = np.array(centres)
        # the mirror image (x -> -x) of each point and element, and how far the net is from
        # mirror-symmetric: what a run at 0° (where the grid shares the mirror plane) starts from
        self.point_mirror, self.mirror_mismatch = mirror_map(self.points)
        self.element_mirror, _ = mirror_map(self.element_centre)
        pm = self.point_mirror
        segs = {(min(a, b), max(a, b)): k for a, b, k, *_ in net["segments"]}
        twins = [segs.get((min(pm[a], pm[b]), max(pm[a], pm[b]))) for a, b in segs]
        self.segments_unmatched = sum(t is None for t in twins)
        self.stiffness_mismatch = max((abs(k - t) / k for k, t in zip(segs.values(), twins) if t is not None),
                                      default=0.0)

    def groups(self, x, region_of, nregions):
        """Masks: whole valve, each leaflet, each leaflet's left and right half."""
        g = {"all": np.ones(len(x), bool)}
        for k, name in enumerate(self.regions[:nregions]):
            m = region_of == k
            g[name] = m
            g[name + "/left"] = m & (x < -HALF_EPS)
            g[name + "/right"] = m & (x > HALF_EPS)
        return g


def displacement_metrics(valve, outdir, R, t):
    frames = sorted((outdir / "frames").glob("frame_*.bin"))
    ref = valve.points
    groups = valve.groups(ref[:, 0], valve.point_region, len(valve.regions))
    peak = 0.0
    for fr in frames:
        x = read_frame(fr)[1]
        back = (x - t) @ R  # R^T (x - t), row by row: the valve's frame
        d = np.linalg.norm(back - ref, axis=1)
        peak = max(peak, float(d.max()))
    out = {"peak_over_time": peak, "end": {}}
    for name, m in groups.items():
        k = int(np.argmax(np.where(m, d, -1.0)))
        out["end"][name] = {"max": float(d[k]), "point": k, "ref_position_mm": (1e3 * ref[k]).round(2).tolist(),
                            "region": valve.regions[valve.point_region[k]] if valve.point_region[k] >= 0 else "chord"}
    return out


def strain_metrics(valve, post):
    with open(post / "elements.csv") as f:
        rows = list(csv.DictReader(f))
    eng = np.array([float(r["principal_eng_strain"]) for r in rows])
    green = np.array([float(r["principal_green_strain"]) for r in rows])
    groups = valve.groups(valve.element_centre[:, 0], valve.element_region, len(valve.regions))
    out = {"end": {}}
    for name, m in groups.items():
        k = int(np.argmax(np.where(m, eng, -1.0)))
        out["end"][name] = {"max": float(eng[k]), "green": float(green[k]), "element": k,
                            "p99": float(np.percentile(eng[m], 99)),
                            "ref_centre_mm": (1e3 * valve.element_centre[k]).round(2).tolist(),
                            "region": valve.regions[valve.element_region[k]]}
    summary = json.loads((post / "summary.json").read_text())
    frames = summary.get("frames") or []
    if frames:
        g = max(fr["max_principal_green_strain"] for fr in frames)
        out["peak_over_time"] = math.sqrt(1 + 2 * g) - 1  # engineering, as the end values
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tools", default=ROOT / "build" / "tools", type=Path)
    ap.add_argument("--work", default=MITRAL / "out" / "orientation", type=Path)
    ap.add_argument("--angles", nargs="+", type=float, default=[0, 45, 22.5, 11.25, 33.75],
                    help="rotations about z [deg], run in this order (default: the extremes first)")
    ap.add_argument("--grids", nargs="+", type=int, default=[48, 64], help="cells per axis of the 44 mm box")
    ap.add_argument("--end", type=float, default=0.01, help="simulated time of the IB runs [s] (dt auto)")
    ap.add_argument("--static-angles", nargs="+", type=float, default=[0, 45])
    ap.add_argument("--no-static", action="store_true", help="skip the structure-only control")
    ap.add_argument("--reuse", action="store_true",
                    help="keep the ibsolve results of an earlier run of the same case (re-post only)")
    ap.add_argument("--report", default=ROOT / "docs" / "orientation-study.md", type=Path)
    a = ap.parse_args()
    a.work.mkdir(parents=True, exist_ok=True)
    tools = a.tools.resolve()

    msh = a.work / "valve_static.msh"
    if not msh.exists():
        run(["gmsh", "-setnumber", "mesh_size", 0.5, "-setnumber", "gap", 1.5, "-2",
             ROOT / "geometry" / "mitral_valve.geo", "-format", "msh41", "-o", msh], msh.with_suffix(".gmsh.log"))
    net = a.work / "valve_static.json"
    if not net.exists():
        run([tools / "fibregen", msh, "--config", MITRAL / "fibregen_valve.json", "--output", net,
             "--grid-spacing", "6.875e-4"], net.with_suffix(".fibregen.log"))
    valve = Valve(net)

    jobs = []
    if not a.no_static:
        jobs += [("static", None, ang) for ang in a.static_angles]
    jobs += [("ib", g, ang) for g in a.grids for ang in a.angles]

    results_file = a.work / "results.json"
    results = {}  # --reuse keeps the solves (their wall times in DIR/wall); the metrics are recomputed
    for kind, grid, ang in jobs:
        tag = f"{kind}{'' if grid is None else grid}_a{ang:g}"
        d = a.work / tag
        d.mkdir(exist_ok=True)
        sc_file = d / "scene.json"
        if kind == "static":
            sc = scene(MITRAL / "scene_static.json", net, sc_file, ang)
        else:
            sc = scene(MITRAL / "scene_quick.json", net, sc_file, ang, grid,
                       {"end": a.end, "dt": "auto", "output_every": a.end / 10})
        outdir = d / "run"
        wall_file = d / "wall"
        if a.reuse and wall_file.exists() and (outdir / "run.json").exists():
            wall = float(wall_file.read_text())
        else:
            wall = run([tools / "ibsolve", sc_file, "--output", outdir, "--threads", 1, "-q"], d / "ibsolve.log")
            wall_file.write_text(f"{wall}\n")
        frames = ["--frames", "all"] if kind == "ib" else []
        run([tools / "ibpost", net, outdir, "--output", outdir / "post", "--no-plots", "--no-vtk", *frames],
            d / "ibpost.log")
        R, t = rot_z(ang), np.array(sc["structures"][0]["translate"], dtype=float)
        rj = json.loads((outdir / "run.json").read_text())
        r = {"kind": kind, "grid": grid, "angle": ang, "wall": wall, "steps": rj.get("steps"),
             "dt": (rj.get("time_step") or {}).get("dt"),
             "disp": displacement_metrics(valve, outdir, R, t), "strain": strain_metrics(valve, outdir / "post")}
        if kind == "static":
            r["static"] = {k: rj.get("static", {}).get(k) for k in ("converged", "iterations", "load_factor")}
        results[tag] = r
        results_file.write_text(json.dumps(results, indent=2))
        print(f"{tag}: {wall:.0f} s, max displacement {1e3 * r['disp']['end']['all']['max']:.3f} mm, "
              f"max principal strain {r['strain']['end']['all']['max']:.4f}", flush=True)
        write_report(a, valve, results)


def stats(values):
    v = np.array(values, dtype=float)
    mean = float(v.mean())
    return mean, float(v.max() - v.min()), float((v.max() - v.min()) / mean) if mean else float("nan")


def fmt_stats(values, scale, unit_fmt):
    mean, spread, rel = stats([scale * x for x in values])
    return f"{mean:{unit_fmt}} | {spread:{unit_fmt}} | {100 * rel:.1f} %"


def per_run_table(valve, runs, kind):
    leaf = valve.regions
    head = ("| angle [°] | max displacement [mm] (leaflet, half) | " +
            " | ".join(f"{n} L / R [mm]" for n in leaf) +
            " | max principal strain (leaflet, half) | " + " | ".join(f"{n} L / R" for n in leaf) +
            (" | peak over time: disp [mm]; strain" if kind == "ib" else " | PTC") + " | wall [s] |")
    lines = [head, "|---" * (5 + 2 * len(leaf)) + "|"]
    for r in runs:
        de, se = r["disp"]["end"], r["strain"]["end"]
        def side(q, name):
            return f"{q['all']['region']}, {half_of(q)}"
        cells = [f"{r['angle']:g}", f"{1e3 * de['all']['max']:.3f} ({side(de, 'all')})"]
        cells += [f"{1e3 * de[n + '/left']['max']:.3f} / {1e3 * de[n + '/right']['max']:.3f}" for n in leaf]
        cells += [f"{se['all']['max']:.4f} ({side(se, 'all')}, el. {se['all']['element']})"]
        cells += [f"{se[n + '/left']['max']:.4f} / {se[n + '/right']['max']:.4f}" for n in leaf]
        if kind == "ib":
            cells.append(f"{1e3 * r['disp']['peak_over_time']:.3f}; {r['strain'].get('peak_over_time', float('nan')):.4f}")
        else:
            cells.append(json.dumps(r.get("static")))
        cells.append(f"{r['wall']:.0f}")
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def stats_rows(valve, runs, kind):
    """Mean, spread (max - min) and relative spread over the angles, one row per quantity."""
    rows = []
    def add(label, vals, scale, f):
        rows.append(f"| {label} | {fmt_stats(vals, scale, f)} |")
    add("max displacement, valve [mm]", [r["disp"]["end"]["all"]["max"] for r in runs], 1e3, ".3f")
    for n in valve.regions:
        add(f"max displacement, {n} [mm]", [r["disp"]["end"][n]["max"] for r in runs], 1e3, ".3f")
    if kind == "ib":
        add("peak displacement over time [mm]", [r["disp"]["peak_over_time"] for r in runs], 1e3, ".3f")
    add("max principal strain, valve", [r["strain"]["end"]["all"]["max"] for r in runs], 1, ".4f")
    if kind == "ib":
        add("peak max principal strain over time", [r["strain"]["peak_over_time"] for r in runs], 1, ".4f")
    for n in valve.regions:
        add(f"max principal strain, {n}", [r["strain"]["end"][n]["max"] for r in runs], 1, ".4f")
        add(f"99th percentile principal strain, {n}", [r["strain"]["end"][n]["p99"] for r in runs], 1, ".4f")
    # mirror asymmetry: how far the two halves of a leaflet differ, relative to their mean
    for n in valve.regions:
        asym = [abs(r["disp"]["end"][n + "/left"]["max"] - r["disp"]["end"][n + "/right"]["max"]) /
                (0.5 * (r["disp"]["end"][n + "/left"]["max"] + r["disp"]["end"][n + "/right"]["max"])) for r in runs]
        rows.append(f"| mirror asymmetry of max displacement, {n}: mean over angles (largest) | "
                    f"{100 * np.mean(asym):.2f} % ({100 * max(asym):.2f} %) | | |")
        asym = [abs(r["strain"]["end"][n + "/left"]["max"] - r["strain"]["end"][n + "/right"]["max"]) /
                (0.5 * (r["strain"]["end"][n + "/left"]["max"] + r["strain"]["end"][n + "/right"]["max"])) for r in runs]
        rows.append(f"| mirror asymmetry of max principal strain, {n}: mean over angles (largest) | "
                    f"{100 * np.mean(asym):.2f} % ({100 * max(asym):.2f} %) | | |")
    return ["| quantity | mean | spread (max − min) | relative spread |", "|---|---|---|---|"] + rows


def half_of(q, tie=1e-6):
    """The mirror half that carries the maximum: "both" where the two halves of that leaflet agree
    to `tie` (relative; at 0° the grid shares the valve's mirror plane), "mid" on the plane."""
    m = q["all"]
    if m["region"] != "chord":
        left, right = q[m["region"] + "/left"]["max"], q[m["region"] + "/right"]["max"]
        if abs(left - right) <= tie * max(left, right):
            return "both"
    x = m["ref_position_mm" if "ref_position_mm" in m else "ref_centre_mm"][0]
    return "left" if x < 0 else "right" if x > 0 else "mid"


def where_line(valve, runs, q):
    """Which leaflet and half carry the maximum at each angle, and whether it changes. The
    index is marked "mirror of K" where it is the mirror image of the one at an earlier angle."""
    places, seen = [], []
    mirror = valve.point_mirror if q == "disp" else valve.element_mirror
    for r in runs:
        m = r[q]["end"]["all"]
        k = m.get("point", m.get("element"))
        twin = None if k in seen else next((j for j in seen if mirror[j] == k and j != k), None)
        places.append((r["angle"], m["region"], half_of(r[q]["end"]), f"{k}" + (f", mirror of {twin}" if twin is not None else "")))
        seen.append(k)
    leaflets = {p[1] for p in places}
    halves = {p[2] for p in places}  # "both" (a tie) is neither
    return places, len(leaflets) > 1, {"left", "right"} <= halves


def write_report(a, valve, results):
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    load = os.getloadavg()
    ib = {}
    for r in results.values():
        if r["kind"] == "ib":
            ib.setdefault(r["grid"], []).append(r)
    static = sorted((r for r in results.values() if r["kind"] == "static"), key=lambda r: r["angle"])
    lines = ["# Grid-orientation sensitivity of the mitral valve", "",
             f"Written by `bench/orientation_study.py {' '.join(sys.argv[1:])}` on {time.strftime('%Y-%m-%d')}, "
             f"commit {commit}, {platform.node()} ({os.cpu_count()} cores, load {load[0]:.1f} when written), "
             f"one thread per run (`ibsolve --threads 1`). Wall times are those of the runs themselves"
             f"{' (kept by --reuse from the invocations that made them)' if a.reuse else ''}.", "",
             "The paper (Section 3.1) found a small break of symmetry in its IB static aortic valve: the leaflet "
             "that deforms most is set by its position relative to the cubic fluid grid, not by the leaflet, and a "
             "finer fluid grid makes the effect smaller. Here the mitral valve is turned about its axis (z) "
             "by each angle (the scene's `structures[].rotate`, about the network's origin, then the scene's "
             "`translate`), and the rotation-invariant results compared: the largest displacement of a fibre "
             "point and the largest first principal strain (engineering, √(1 + 2 E1) − 1, of ibpost's "
             "elements), of the valve, of each leaflet and of each leaflet's mirror half (the valve is "
             "symmetric about x = 0 in its own frame; positions rotated back; L: x < 0, R: x > 0). "
             "At 0° the grid shares the valve's mirror plane, so both halves see the same discretisation; "
             f"the network itself is mirror-symmetric to {1e9 * valve.mirror_mismatch:.0f} nm (the farthest "
             f"point from the nearest mirror image of another; {valve.segments_unmatched} segments without a "
             f"mirror twin, twins' stiffnesses equal to {valve.stiffness_mismatch:.0e} relative), so an "
             "asymmetry at 0° grows from that or from round-off, not from the grid. What the figures say: "
             "docs/validation.md, \"Grid orientation\".", ""]
    for grid in sorted(ib):
        runs = sorted(ib[grid], key=lambda r: r["angle"])
        h = 44.0 / grid
        lines += [f"## IB: the valve closing in water, {grid}³ cells (h = {h:.4f} mm)", "",
                  f"The quick scene (examples/mitral/scene_quick.json: 44 mm periodic box of water, 2 kPa on "
                  f"both leaflets ramped over 1 ms), {1e3 * a.end:g} ms with \"dt\": \"auto\" "
                  f"(dt = {runs[0]['dt']:.3g} s, {runs[0]['steps']} steps). Values at the end of the run; "
                  "the last column is the largest value over the 11 frames.", ""]
        lines += per_run_table(valve, runs, "ib")
        angles = ", ".join(f"{r['angle']:g}" for r in runs)
        lines += ["", f"Over the {len(runs)} angles ({angles}°):", ""]
        lines += stats_rows(valve, runs, "ib")
        for q, label in (("disp", "displacement"), ("strain", "principal strain")):
            places, leaf_changes, half_changes = where_line(valve, runs, q)
            lines += ["", f"Largest {label} at: " + "; ".join(
                f"{ang:g}° {reg} {half} ({'point' if q == 'disp' else 'element'} {idx})"
                for ang, reg, half, idx in places) +
                f". The leaflet carrying it {'changes' if leaf_changes else 'does not change'} with the angle; "
                f"the half {'changes' if half_changes else 'does not change'}."]
        lines.append("")
    if len(ib) > 1:
        lines += ["## Spread against the grid", "",
                  "Each cell: mean over the angles; spread (max − min); relative spread. \"end\": at the end of "
                  "the run; \"peak\": the largest over its frames.", "",
                  "| grid | h [mm] | max displacement, end [mm] | max displacement, peak [mm] | "
                  "max principal strain, end | max principal strain, peak | "
                  + " | ".join(f"99th percentile strain, {n}, end" for n in valve.regions) +
                  " | wall per run [s] |", "|---" * (7 + len(valve.regions)) + "|"]
        for grid in sorted(ib):
            runs = ib[grid]
            cells = [f"{grid}³ ({len(runs)} angles)", f"{44.0 / grid:.3f}",
                     fmt_stats([r["disp"]["end"]["all"]["max"] for r in runs], 1e3, ".3f"),
                     fmt_stats([r["disp"]["peak_over_time"] for r in runs], 1e3, ".3f"),
                     fmt_stats([r["strain"]["end"]["all"]["max"] for r in runs], 1, ".4f"),
                     fmt_stats([r["strain"]["peak_over_time"] for r in runs], 1, ".4f")]
            cells += [fmt_stats([r["strain"]["end"][n]["p99"] for r in runs], 1, ".4f") for n in valve.regions]
            cells.append(f"{np.mean([r['wall'] for r in runs]):.0f}")
            lines.append("| " + " | ".join(c.replace(" | ", "; ") for c in cells) + " |")
        lines.append("")
    if static:
        lines += ["## Control: the structure-only static closure (no grid)", "",
                  "examples/mitral/scene_static.json (16 kPa on both leaflets, PTC, tension-only springs, "
                  "contact), with the same rotation. Mode `\"static\"` has no fluid, so the grid plays no part and "
                  "any difference comes from round-off in the rotated coordinates, amplified by the solver's path "
                  "to an equilibrium that need not be unique where fibres are slack.", ""]
        lines += per_run_table(valve, static, "static")
        if len(static) > 1:
            lines += [""] + stats_rows(valve, static, "static")
        lines.append("")
    a.report.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
