#!/usr/bin/python3
"""The valves in pulsatile flow at the paper's four flow rates (issue 7, Section 3.2), through
the tools.

Runs examples/<valve>/scene_flowN.json (valve and tethered housing in the 80 x 80 x 160 mm
tube box, Poiseuille inflow from flowN.csv, the Eulerian penalty wall) for each valve and
flow, on one fluid grid (default the examples' 72 x 72 x 144, h = 1.11 mm; --grid 32 32 64
is h = 2.5 mm, the cell count of the paper's 64 x 32 x 32, where the pressure drop comes out
several times the finer grids' (docs/benchmarks-cases.md, section 5: the mitral valve at flow
4 over grids)), with "dt": "auto" (--dt), no snapshots, and reads probes.csv:

  peak dp          the largest pressure drop across the valve over the run [mmHg] and when
  first maximum    the first local maximum of dp above 1 mmHg (the paper's "peak opening
                   gradient" is such a first peak, before the leaflets separate)
  dp at peak flow  dp at the output time nearest the flow's maximum (the paper's aortic
                   "at the peak flow rate" figures)
  opening, closing the orifice area's crossings of min + 10 % (max - min) (ibsolve's rule)
  area gain        max - min of the orifice area (the probe counts the tube section outside the
                   valve too, so its minimum is not zero)
  effective area   Q / sqrt(2 dp / rho) at the flow's peak [mm^2]

and compares them with the paper's figures. The run ends --end-margin after the flow's
forward phase (or at --end), so the opening, the peak and the closure are in it.

    bench/flow_study.py                             mitral and aortic, flows 1-4, 72x72x144
                                                    (~1 h of one core per run)
    bench/flow_study.py --valves mitral --flows 4 --grid 32 32 64   (~6 min)
    bench/flow_study.py --reuse                     re-read the runs done, run the missing ones

The report (docs/flow-study.md by default, plots in docs/figures/<report name>_<valve>.png) is
rewritten after every run, so an interrupted study leaves the tables of the runs it finished.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import platform
import subprocess
import time
from pathlib import Path

import numpy as np

from study_tools import PA_PER_MMHG, ROOT, flow_scene, run, valve_crossings, valve_networks, valve_probes

RHO = 1000.0
# Section 3.2. The aortic opening peaks rise with the flow (flows 1-4); the mitral list and the
# aortic "at the peak flow rate" list fall, so they are read as flows 4, 3, 2, 1: the text puts
# the mitral 27.5 mmHg at flow 4 ("At t = 0.06 s the maximum pressure gradient of 27.5 mmHg is
# reached", flow rate 4), and a larger flow gives a larger gradient at its peak.
PAPER = {
    "aortic": {"opening_ib": [10.5, 13, 14.5, 19], "opening_exp": [6.5, 8, 11, 14],
               "peak_flow_ib": [3, 5, 7, 12], "peak_flow_exp": [3, 5, 7.5, 15]},
    "mitral": {"opening_ib": [13, 16, 20, 27.5], "opening_exp": [11.5, 13, 21, 25]},
}
PAPER_OPENING_TIMES = {"aortic": "opening begins 0.024 s, fully open 0.04 s (flow 4, Fig. 10); "
                                 "experiment < 0.02 s",
                       "mitral": "0.07-0.13 s computed, 0.025-0.04 s measured (issue 7); full opening "
                                 "at 0.1 s for flow 4"}


def waveform_file(example, flow, folder=None) -> Path:
    return (Path(folder) if folder else ROOT / "examples" / example) / f"flow{flow}.csv"


def waveform(path):
    """(end of the forward flow [s], peak flow [L/min]) of a flowN.csv."""
    d = np.loadtxt(path, delimiter=",", skiprows=1)
    return float(d[d[:, 1] > 0, 0].max()), float(d[:, 1].max())


def first_maximum(t, dp, floor=1.0):
    """The first interior local maximum of dp above floor [mmHg]: (t, dp), or (nan, nan)."""
    for i in range(1, len(dp) - 1):
        if dp[i] > floor and dp[i] >= dp[i - 1] and dp[i] > dp[i + 1]:
            return float(t[i]), float(dp[i])
    return float("nan"), float("nan")


def metrics(results):
    p = valve_probes(results)
    t, dp, q, area = p["t"], p["dp"], p["flow"], p["area"]
    k = int(np.argmax(dp))
    kq = int(np.argmax(q))
    opening, closing = valve_crossings(t, area)
    t_open = opening[0] if opening else float("nan")
    t_close = next((c for c in closing if c > t_open), float("nan"))
    t_first, dp_first = first_maximum(t, dp)
    dp_q = dp[kq] * PA_PER_MMHG
    return {"t": t.tolist(), "dp": dp.tolist(), "flow": q.tolist(), "area": area.tolist(),
            "peak": float(dp[k]), "t_peak": float(t[k]), "first_max": dp_first, "t_first_max": t_first,
            "q_peak": float(q[kq]), "t_q_peak": float(t[kq]), "dp_at_q_peak": float(dp[kq]),
            "effective_area_mm2": float(1e6 * (q[kq] / 6e4) / math.sqrt(2 * dp_q / RHO)) if dp_q > 0 else float("nan"),
            "area_gain_mm2": float(1e6 * (area.max() - area.min())), "opening": t_open,
            "closing": t_close}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tools", default=ROOT / "build" / "tools", type=Path)
    ap.add_argument("--valves", nargs="+", default=["mitral", "aortic"], choices=["mitral", "aortic"])
    ap.add_argument("--flows", nargs="+", type=int, default=[4, 3, 2, 1], choices=[1, 2, 3, 4])
    ap.add_argument("--grid", nargs=3, type=int, default=[72, 72, 144], help="cells along x, y, z (default 72 72 144)")
    ap.add_argument("--end", type=float, help="simulated time of each run [s] (default: end of forward flow + margin)")
    ap.add_argument("--end-margin", type=float, default=0.05, help="[s] after the forward flow's end (0.05)")
    ap.add_argument("--dt", default="auto",
                    help='time step: "auto" (default: the stability estimate x 0.5), "scene" (the example\'s), or seconds')
    ap.add_argument("--waveforms", type=Path,
                    help="folder with flowN.csv to use instead of the example's (make_waveforms.py --out)")
    ap.add_argument("--housing-mesh-size", type=float,
                    help="[mm] mesh the housing at this size instead of the example's 0.55 mm (e.g. h/2 for the grid)")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--work", type=Path, help="work folder (default examples/<valve>/out/flow_study_<grid>)")
    ap.add_argument("--reuse", action="store_true", help="keep runs already done (same folder), run the rest")
    ap.add_argument("--report", default=ROOT / "docs" / "flow-study.md", type=Path)
    a = ap.parse_args()
    tools = a.tools.resolve()
    for t in ("ibsolve", "fibregen"):
        if not (tools / t).is_file():
            raise SystemExit(f"flow_study.py: {tools / t} not found (build it, or pass --tools DIR)")
    gtag = "x".join(map(str, a.grid))
    started = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    load0 = os.getloadavg()
    results = {}
    for valve in a.valves:
        work = a.work / valve if a.work else ROOT / "examples" / valve / "out" / f"flow_study_{gtag}"
        if a.housing_mesh_size:
            nets = valve_networks(run, tools, work / f"networks_housing_{a.housing_mesh_size:g}mm", valve,
                                  housing_mesh_size=a.housing_mesh_size)
        else:
            nets = valve_networks(run, tools, work / "networks", valve)
        for flow in a.flows:
            wave = waveform_file(valve, flow, a.waveforms)
            forward, q_target = waveform(wave)
            end = a.end if a.end else round(forward + a.end_margin, 6)
            d = work / f"flow{flow}"
            d.mkdir(parents=True, exist_ok=True)
            res = d / "results"
            wall_file = d / "wall"
            if a.reuse and wall_file.exists() and (res / "run.json").exists() and \
                    json.loads((res / "run.json").read_text()).get("status") == "completed":
                wall = float(wall_file.read_text())
            else:
                sc = flow_scene(valve, flow, nets, a.grid, end)
                sc["flow"]["waveform"] = str(wave.resolve())
                if a.dt != "scene":
                    sc["time"]["dt"] = a.dt if a.dt == "auto" else float(a.dt)
                (d / "scene.json").write_text(json.dumps(sc, indent=1))
                made = f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, commit {git_commit()}, " \
                       f"load {os.getloadavg()[0]:.1f}"
                wall = run([tools / "ibsolve", d / "scene.json", "--output", res, "--threads", a.threads, "-q"],
                           d / "ibsolve.log")
                wall_file.write_text(f"{wall}\n")
                (d / "made").write_text(made + "\n")
            rj = json.loads((res / "run.json").read_text())
            m = metrics(res)
            made_file = d / "made"
            m.update(made=made_file.read_text().strip() if made_file.exists() else "?")
            m.update(valve=valve, flow=flow, end=end, q_target=q_target, wall=wall, steps=rj["steps"], dt=rj["time_step"]["dt"],
                     points=rj["points"], status=rj["status"], threads=rj["threads"])
            results[(valve, flow)] = m
            print(f"{valve} flow {flow}: {wall:.0f} s, peak dp {m['peak']:.1f} mmHg at {m['t_peak']:.3f} s, "
                  f"first maximum {m['first_max']:.1f} at {m['t_first_max']:.3f} s, opening {m['opening']:.4f} s",
                  flush=True)
            write_report(a, results, started, load0)


def git_commit():
    try:
        c = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT,
                               capture_output=True, text=True).stdout
        return c.strip() + (" (working tree with changes)" if dirty.strip() else "")
    except OSError:
        return "?"


def fmt(x, f=".1f"):
    return "–" if x is None or not math.isfinite(x) else format(x, f)


def write_report(a, results, started, load0):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig_dir = a.report.parent / "figures"
    fig_dir.mkdir(parents=True, exist_ok=True)
    L = []
    w = L.append
    gtag = "×".join(map(str, a.grid))
    dt_text = {"auto": '`"dt": "auto"` (0.5 × the stability estimate)',
               "scene": "the example scene's"}.get(a.dt, f"{a.dt} s")
    w("# The valves in pulsatile flow at the four flow rates (issue 7, Section 3.2)\n")
    w(f"**Generated by `bench/flow_study.py`; do not edit by hand.** Report written {started}, commit {git_commit()}, "
      f"{platform.node()}, load average at the start {load0[0]:.2f}, now {os.getloadavg()[0]:.2f}. Each run: "
      f"`examples/<valve>/scene_flowN.json` on a {gtag} grid (h = {80 / a.grid[0]:.2f} mm"
      f"{': the cell count of the paper' + chr(8217) + 's 64 × 32 × 32' if a.grid[0] == 32 else ''}; the examples "
      f"ship 72 × 72 × 144), time step {dt_text}, no snapshots, "
      f"{a.threads} thread(s), networks as `examples/<valve>/run.sh` makes them"
      f"{f' but the housing meshed at {a.housing_mesh_size:g} mm' if a.housing_mesh_size else ''}, run "
      f"{'to ' + format(a.end, 'g') + ' s' if a.end else f'to {a.end_margin:g} s after the forward flow ends'}"
      f"{', flow waveforms from ' + str(a.waveforms) if a.waveforms else ''}. "
      "Pressure drop `dp_valve` (means over tube sections 1 cm upstream and 3 cm (mitral) / 2.5 cm (aortic) "
      "downstream), flow through the section at z = 2 cm (the flow forcing's integral control makes it the prescribed "
      "F(t) within a few per cent, docs/validation.md \"Integral control of the flow forcing\"; runs without it "
      "delivered 22-37 % less at this grid), orifice area from the rebuilt quads.\n")
    w("```sh\n" + "bench/flow_study.py " + " ".join(
        (["--valves", *a.valves] if a.valves != ["mitral", "aortic"] else []) +
        (["--flows", *map(str, a.flows)] if a.flows != [4, 3, 2, 1] else []) +
        (["--grid", *map(str, a.grid)] if a.grid != [72, 72, 144] else []) +
        (["--dt", a.dt] if a.dt != "auto" else []) +
        (["--waveforms", str(a.waveforms)] if a.waveforms else []) +
        (["--housing-mesh-size", format(a.housing_mesh_size, "g")] if a.housing_mesh_size else []) +
        (["--threads", str(a.threads)] if a.threads != 1 else [])) + "\n```\n")
    for valve in a.valves:
        rows = sorted((m for (v, _), m in results.items() if v == valve), key=lambda m: m["flow"])
        if not rows:
            continue
        pp = PAPER[valve]
        w(f"## {valve.capitalize()} valve\n")
        w("| flow | peak Q delivered / prescribed [L/min] | run to [s] | dt [µs] | steps | wall [s] | peak dp [mmHg] (t [s]) | first "
          "maximum of dp (t [s]) | paper, opening peak: IB / measured | dp at peak flow | "
          + ("paper, at peak flow: IB / measured | " if "peak_flow_ib" in pp else "") +
          "opening [s] | closing [s] | orifice area gain [mm²] | effective area at peak flow [mm²] |")
        w("| " + " | ".join(["---"] * (15 if "peak_flow_ib" in pp else 14)) + " |")
        for m in rows:
            i = m["flow"] - 1
            cells = [str(m["flow"]), f"{fmt(m['q_peak'])} / {m['q_target']:.1f}", f"{m['end']:g}", f"{1e6 * m['dt']:.2f}", str(m["steps"]),
                     f"{m['wall']:.0f}" + ("" if m["status"] == "completed" else f" ({m['status']})"),
                     f"{fmt(m['peak'])} ({fmt(m['t_peak'], '.3f')})",
                     f"{fmt(m['first_max'])} ({fmt(m['t_first_max'], '.3f')})",
                     f"{pp['opening_ib'][i]:g} / {pp['opening_exp'][i]:g}", fmt(m["dp_at_q_peak"])]
            if "peak_flow_ib" in pp:
                cells.append(f"{pp['peak_flow_ib'][i]:g} / {pp['peak_flow_exp'][i]:g}")
            cells += [fmt(m["opening"], ".4f"), fmt(m["closing"], ".4f"), fmt(m["area_gain_mm2"], ".0f"),
                      fmt(m["effective_area_mm2"], ".0f")]
            w("| " + " | ".join(cells) + " |")
        w("\nRuns made (start, commit, load average): " +
          "; ".join(f"flow {m['flow']}: {m['made']}" for m in rows) + ".")
        w(f"\nPaper's opening times: {PAPER_OPENING_TIMES[valve]}.\n")
        fig = fig_dir / f"{a.report.stem}_{valve}.png"
        f, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4))
        for m in rows:
            ax1.plot(m["t"], m["dp"], label=f"flow {m['flow']}", lw=1)
            ax2.plot(m["t"], np.array(m["area"]) * 1e6, label=f"flow {m['flow']}", lw=1)
        ax1.set_xlabel("t [s]")
        ax1.set_ylabel("dp across the valve [mmHg]")
        ax1.set_title(f"{valve}: pressure drop ({gtag})", fontsize=10)
        ax2.set_xlabel("t [s]")
        ax2.set_ylabel("orifice area [mm²]")
        ax2.set_title(f"{valve}: orifice area", fontsize=10)
        for ax in (ax1, ax2):
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=7)
        f.tight_layout()
        f.savefig(fig, dpi=110)
        plt.close(f)
        w(f"![{valve}: pressure drop and orifice area against time]({os.path.relpath(fig, a.report.parent)})\n")
    a.report.write_text("\n".join(L))


if __name__ == "__main__":
    main()
