#!/usr/bin/python3
"""Bending stiffness on the mitral valve (issue 8): what the beams change, through the tools.

fibregen's `"bending"` factor (docs/fibregen.md, "Bending beams") scales the plate modulus
E h^3 / 12 of the leaflets. This script builds the valve network for several factors and runs

  closure  the quick scene (examples/mitral/scene_quick.json): the valve alone in a 44 mm box
           of water, a 2 kPa closing pressure ramped over 1 ms, 2 ms of dynamics (or
           --closure-end seconds with "dt": "auto"). ibpost's
           fold angle (the largest angle between an element's normal and a neighbour's; the
           crimping indicator of Fig. 14) and the displacement at the end.
  static   (with --static) the static closure (examples/mitral/scene_static.json: 16 kPa,
           structure only, PTC with tension-only springs): fold angles, iterations, wall time.
  opening  (with --opening) the first --opening-end seconds of flow 4 in the tube
           (examples/mitral/scene_flow4.json, "end" shortened, "dt": "auto": the same step
           for every factor, set by the housing's tethers): the time the orifice area
           first reaches --open-fraction of its largest value, from probes.csv.

and writes a markdown report (tables, the commands, machine and commit).

    bench/bending_study.py                           closure only, factors 0 1 10 100
    bench/bending_study.py --opening --factors 0 10  also the opening of flow 4 (slow: ~30 min
                                                     of one core per factor and 0.12 s)
    bench/bending_study.py --static --closure-end 0.01 --opening --opening-factors 0 10 --reuse
                                                     the report in docs (after the runs above)
    ... --reuse                                      post-process again, keeping the solves
"""
import argparse
import csv
import json
import os
import platform
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from study_tools import run

ROOT = Path(__file__).resolve().parent.parent
MITRAL = ROOT / "examples" / "mitral"



def mesh(geo, msh, **numbers):
    if msh.exists():
        return
    args = ["gmsh", "-2", ROOT / "geometry" / geo, "-format", "msh41", "-o", msh]
    for k, v in numbers.items():
        args[1:1] = ["-setnumber", k, str(v)]
    run(args, msh.with_suffix(".gmsh.log"))


def network(tools, msh, config, factor, out, spacing):
    cfg = json.loads(config.read_text())
    for rule in cfg["surfaces"].values():
        rule["bending"] = factor
    cfg_file = out.with_suffix(".config.json")
    cfg_file.write_text(json.dumps(cfg, indent=2))
    run([tools / "fibregen", msh, "--config", cfg_file, "--output", out, "--grid-spacing", spacing],
        out.with_suffix(".fibregen.log"))
    net = json.loads(out.read_text())
    return len(net.get("beams", []))


def scene(template, networks, out, **time_overrides):
    s = json.loads(template.read_text())
    for st, net in zip(s["structures"], networks):
        st["network"] = str(net)
    if time_overrides:
        s["time"].update(time_overrides)
    s.pop("snapshots", None)  # the study reads frames and probes only
    out.write_text(json.dumps(s, indent=2))
    return out


def fold_metrics(post):
    summary = json.loads((post / "summary.json").read_text())
    frame = summary["frames"][-1] if "frames" in summary else summary
    return frame, summary


def opening_events(probes, fraction):
    """From probes.csv: the peak pressure drop (the paper's marker of the onset of opening,
    Section 3.2.2) and when the orifice area has gained `fraction` and 90 % of its rise in
    the run. The area probe counts the tube section the leaflets do not cover, so it starts
    at the closed valve's value; the rise is measured from there."""
    t, area, dp = [], [], []
    with open(probes) as f:
        for row in csv.DictReader(f):
            t.append(float(row["time"]))
            area.append(float(row["orifice_area"]))
            dp.append(float(row["dp_valve_mmHg"]))
    k = max(range(len(dp)), key=lambda i: dp[i])
    rise = max(area) - area[0]
    def first(frac):
        return next((ti for ti, a in zip(t, area) if a - area[0] >= frac * rise), float("nan"))
    def at(ts):  # the nearest probe row
        i = min(range(len(t)), key=lambda i: abs(t[i] - ts))
        return {"t": t[i], "dp_mmHg": dp[i], "area_rise": area[i] - area[0]}
    return {"dp_peak_mmHg": dp[k], "dp_peak_time": t[k], "area_closed": area[0], "area_max": max(area),
            "open_time": first(fraction), "open_time_90": first(0.9),
            "samples": [at(ts) for ts in (0.02, 0.04, 0.06, 0.08, 0.10, 0.12) if ts <= t[-1] + 1e-9]}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tools", default=ROOT / "build" / "tools", type=Path)
    ap.add_argument("--work", default=MITRAL / "out" / "bending", type=Path)
    ap.add_argument("--factors", nargs="+", type=float, default=[0, 1, 10, 100])
    ap.add_argument("--opening", action="store_true", help="also run the opening of flow 4")
    ap.add_argument("--static", action="store_true", help="also run the static closure at 16 kPa")
    ap.add_argument("--opening-end", type=float, default=0.12)
    ap.add_argument("--opening-factors", nargs="+", type=float, help="factors of the opening runs (default: --factors)")
    ap.add_argument("--closure-end", type=float, default=0.0,
                    help="run the closure this long [s] with \"dt\": \"auto\" (default: the quick scene as is, 2 ms)")
    ap.add_argument("--open-fraction", type=float, default=0.5)
    ap.add_argument("--jobs", type=int, default=2, help="runs at a time (one thread each)")
    ap.add_argument("--reuse", action="store_true",
                    help="keep the ibsolve results of an earlier run of the same case (re-post only)")
    ap.add_argument("--report", default=ROOT / "docs" / "bending-study.md", type=Path)
    a = ap.parse_args()
    a.work.mkdir(parents=True, exist_ok=True)
    tools = a.tools.resolve()

    mesh("mitral_valve.geo", a.work / "valve_static.msh", mesh_size=0.5, gap=1.5)
    if a.opening:
        mesh("mitral_valve.geo", a.work / "valve_dynamic.msh", mesh_size=0.8, gap=2.5)
        mesh("mitral_housing.geo", a.work / "housing.msh", mesh_size=0.55, gap=2.5)
        run([tools / "fibregen", a.work / "housing.msh", "--config", MITRAL / "fibregen_housing.json",
             "--output", a.work / "housing.json"], a.work / "housing.fibregen.log")

    jobs = []
    rows = {}
    for f in a.factors:
        tag = f"b{f:g}"
        d = a.work / tag
        d.mkdir(exist_ok=True)
        beams = network(tools, a.work / "valve_static.msh", MITRAL / "fibregen_valve.json", f, d / "valve_static.json",
                        "6.875e-4")
        rows[f] = {"beams": beams}
        longer = {"end": a.closure_end, "dt": "auto", "output_every": a.closure_end / 10} if a.closure_end > 0 else {}
        jobs.append(("closure", f, scene(MITRAL / "scene_quick.json", [d / "valve_static.json"], d / "scene_quick.json",
                                         **longer), d / "quick", d / "valve_static.json"))
        if a.static:
            jobs.append(("static", f, scene(MITRAL / "scene_static.json", [d / "valve_static.json"],
                                            d / "scene_static.json"), d / "static", d / "valve_static.json"))
        if a.opening and f in (a.opening_factors or a.factors):
            network(tools, a.work / "valve_dynamic.msh", MITRAL / "fibregen_valve.json", f, d / "valve_dynamic.json",
                    "1.1111e-3")
            sc = json.loads((MITRAL / "scene_flow4.json").read_text())
            sc["flow"]["waveform"] = str(MITRAL / sc["flow"]["waveform"])
            (d / "flow4_template.json").write_text(json.dumps(sc))
            jobs.append(("opening", f,
                         scene(d / "flow4_template.json", [d / "valve_dynamic.json", a.work / "housing.json"],
                               d / "scene_opening.json", end=a.opening_end, output_every=0.002, dt="auto"),
                         d / "opening", d / "valve_dynamic.json"))

    def solve(job):
        kind, f, sc, outdir, net = job
        wall_file = outdir.with_suffix(".wall")
        if a.reuse and wall_file.exists() and (outdir / "run.json").exists():
            wall = float(wall_file.read_text())
        else:
            wall = run([tools / "ibsolve", sc, "--output", outdir, "--threads", 1, "-q"], outdir.with_suffix(".log"))
            wall_file.write_text(f"{wall}\n")
        frames = ["--frames", "all"] if kind == "opening" else []  # the fold angle's history
        run([tools / "ibpost", net, outdir, "--output", outdir / "post", "--no-plots", "--no-vtk", *frames],
            outdir.with_suffix(".post.log"))
        return kind, f, outdir, wall

    with ThreadPoolExecutor(a.jobs) as pool:
        for kind, f, outdir, wall in pool.map(solve, jobs):
            r = rows[f]
            r[kind + "_wall"] = wall
            frame, _ = fold_metrics(outdir / "post")
            r[kind + "_post"] = frame
            if kind == "static":
                rj = json.loads((outdir / "run.json").read_text())
                r["static_run"] = {k: rj.get("static", {}).get(k) for k in ("converged", "iterations", "load_factor")}
            if kind == "opening":
                r.update(opening_events(outdir / "probes.csv", a.open_fraction))
                frames = json.loads((outdir / "post" / "summary.json").read_text())["frames"]
                for x in r["samples"]:
                    nearest = min(frames, key=lambda fr: abs(fr["time"] - x["t"]))
                    x["fold_p95"] = nearest["fold_angle_deg"]["p95"]
                    x["fold_above_30"] = nearest["fold_angle_deg"]["fraction_above_30"]
            print(f"{kind} bending {f:g}: {wall:.0f} s", flush=True)

    (a.work / "results.json").write_text(json.dumps(rows, indent=2, default=str))
    write_report(a, rows)


def fold_table(rows, kind, extra):
    """Fold angles and displacement at the end of one kind of run, a row per factor."""
    nan = float("nan")
    out = [f"| bending | {extra[0]} | fold angle max [°] | p95 [°] | mean [°] | elements above 30° | "
           "max displacement [mm] | wall [s] |", "|---|---|---|---|---|---|---|---|"]
    for f, r in rows.items():
        post = r.get(kind + "_post") or {}
        fa = post.get("fold_angle_deg") or {}
        out.append(f"| {f:g} | {extra[1](r)} | {fa.get('max', nan):.1f} | {fa.get('p95', nan):.1f} | "
                   f"{fa.get('mean', nan):.2f} | {fa.get('fraction_above_30', nan):.3f} | "
                   f"{1e3 * post.get('max_point_displacement', nan):.2f} | {r.get(kind + '_wall', nan):.0f} |")
    return out


def write_report(a, rows):
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    load = os.getloadavg()
    lines = ["# Bending stiffness on the mitral valve", "",
             f"Written by `bench/bending_study.py {' '.join(sys.argv[1:])}` on {time.strftime('%Y-%m-%d')}, "
             f"commit {commit}, {platform.node()} ({os.cpu_count()} cores, load {load[0]:.1f} when written), "
             f"one thread per run. Wall times are those of the runs themselves"
             f"{' (kept by --reuse from the invocations that made them)' if a.reuse else ''}.", "",
             "`bending` is fibregen's factor on the plate modulus E h³/12 (1 = the leaflets' own, "
             "E = 5.4 MPa, h = 0.1 mm; 0 = the paper's model, no beams).", "",
             f"## Closure: the quick scene (2 kPa closing pressure ramped over 1 ms, "
             f"{1e3 * (a.closure_end or 0.002):g} ms{', dt auto' if a.closure_end else ''})", ""]
    lines += fold_table(rows, "closure", extra=("beams", lambda r: str(r["beams"])))
    if a.static:
        lines += ["", "## Static closure at 16 kPa (structure only)", ""]
        lines += fold_table(rows, "static", extra=("solve", lambda r: json.dumps(r.get("static_run"))))
    if a.opening:
        lines += ["", f"## Opening: the first {a.opening_end} s of flow 4 in the tube", "",
                  "The orifice area is the tube section the leaflets do not cover (it starts at the closed "
                  f"valve's value); opening times are when it has gained {a.open_fraction:g} and 0.9 of its rise "
                  "in the run. The paper (Section 3.2.2, flow 4): the pressure drop peaks at 27.5 mmHg at "
                  "0.06 s, then the leaflets open, fully by 0.1 s (experiment: 0.025-0.04 s).", "",
                  f"| bending | peak pressure drop [mmHg] | at [s] | open ({a.open_fraction:g}) [s] | open (0.9) [s] | "
                  "orifice area closed -> largest [mm²] | wall [s] |", "|---|---|---|---|---|---|---|"]
        nan = float("nan")
        for f, r in rows.items():
            if "opening_wall" not in r:
                continue
            lines.append(f"| {f:g} | {r.get('dp_peak_mmHg', nan):.1f} | {r.get('dp_peak_time', nan):.3f} | "
                         f"{r.get('open_time', nan):.3f} | {r.get('open_time_90', nan):.3f} | "
                         f"{1e6 * r.get('area_closed', nan):.0f} -> {1e6 * r.get('area_max', nan):.0f} | "
                         f"{r.get('opening_wall', nan):.0f} |")
        lines += ["", "Over the run: pressure drop [mmHg]; orifice-area rise [mm²]; fold angle p95 [°]; elements "
                  "with a fold above 30°:", "",
                  "| bending | " + " | ".join(f"{x['t']:.2f} s" for x in next(
                      (r["samples"] for r in rows.values() if "samples" in r), [])) + " |"]
        lines.append("|---" * (1 + len(next((r["samples"] for r in rows.values() if "samples" in r), []))) + "|")
        for f, r in rows.items():
            if "samples" in r:
                lines.append(f"| {f:g} | " + " | ".join(
                    f"{x['dp_mmHg']:.1f}; {1e6 * x['area_rise']:.0f}; {x['fold_p95']:.0f}°; {100 * x['fold_above_30']:.0f} %"
                    for x in r["samples"]) + " |")
    a.report.write_text("\n".join(lines) + "\n")
    print(f"wrote {a.report}")


if __name__ == "__main__":
    main()
