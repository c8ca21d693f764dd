"""Whole-case benchmark of issue 9, for bench/cases.py: the dynamic mitral valve at flow 4
(examples/mitral/scene_flow4.json: the valve and its tethered housing in the 80 x 80 x 160 mm
periodic box, Poiseuille inflow from flow4.csv, the Eulerian penalty wall), run time against
the error of its pressure drop, on several fluid grids.

The networks are the example's (examples/valve_cases.sh, dynamic_meshes: valve mesh_size 0.8
mm, housing 0.55 mm) and the same on every grid: only the fluid grid changes, and with it the
time step ("dt": "auto", set by the housing's tethers, ~ sqrt(h)). Each grid runs the scene
to END (past the flow's peak, 34 L/min at 0.14 s), without snapshots; the errors are against
the finest grid:

  peak error    of the largest pressure drop dp_valve over the run [mmHg] (Section 3.2's
                "peak opening gradient")
  series error  of the whole dp_valve series, ||dp - dp_ref||_2 / ||dp_ref||_2 over the
                output times (every 5 ms)

The coarsest grid (32 x 32 x 64, h = 2.5 mm: the cell count of the paper's 64 x 32 x 32) also runs
the whole cycle (0.75 s), the issue's "one cycle of the dynamic mitral valve at 64 x 32 x 32"
whole case (paper: 9 CPU days), twice: with the example's networks, and with the housing meshed
for that grid (mesh_size h/2 = 1.25 mm instead of 0.55 mm: 7 042 points instead of 36 480, and
fewer tethers per grid cell, so a larger "auto" dt), as a user would mesh it for that grid.
"""
from __future__ import annotations

import math

import numpy as np

from study_tools import flow_scene, opening_time, save_figure, valve_networks, valve_probes

HEADING = "## 5. The dynamic mitral valve at flow 4: run time against grid"
GRIDS = [(32, 32, 64), (48, 48, 96), (72, 72, 144)]   # the last is the reference
SMOKE_GRIDS = [(16, 16, 32), (24, 24, 48)]
DEFAULT_GRID = (72, 72, 144)                          # examples/mitral/scene_flow4.json
END, SMOKE_END = 0.16, 0.004
CYCLE_END = 0.75


def _row(grid, run, wall, rss, results):
    p = valve_probes(results)
    t, dp, q, area = p["t"], p["dp"], p["flow"], p["area"]
    k = int(np.argmax(dp))
    integ = run["timings"]["integrator"]
    return dict(grid=tuple(grid), cells=int(np.prod(grid)), h=0.08 / grid[0], dt=run["time_step"]["dt"],
                steps=run["steps"], wall=wall, rss=rss, ms_per_step=1e3 * run["timings"]["seconds_per_step"],
                fft_share=integ["fft"] / integ["total"], peak=float(dp[k]), t_peak=float(t[k]), q_peak=float(q.max()),
                opening=opening_time(t, area), t=t, dp=dp, status=run["status"])


def run_case(R, smoke, threads=None):
    """The grids (coarse to fine) to END, then the coarsest over the whole cycle (full run only).
    Returns (rows, cycle row or None, meta)."""
    nets = valve_networks(R.run, R.tools, R.work / "dynamic_mitral", "mitral")
    grids, end = (SMOKE_GRIDS, SMOKE_END) if smoke else (GRIDS, END)
    every = 0.001 if smoke else 0.005
    rows = []
    for grid in grids:
        res, run, wall, rss = R.ibsolve(flow_scene("mitral", 4, nets, grid, end, every), f"dynamic_mitral_{grid[0]}", repeats=0)
        rows.append(_row(grid, run, wall, rss, res))
    points = run["points"]  # of the grid runs (the matched-housing cycle below has fewer)
    ref = rows[-1]
    for r in rows:
        is_ref = r is ref
        n = min(len(r["dp"]), len(ref["dp"]))
        r["err"] = float("nan") if is_ref else abs(r["peak"] - ref["peak"]) / ref["peak"]
        r["err_series"] = float("nan") if is_ref else float(np.linalg.norm(r["dp"][:n] - ref["dp"][:n]) /
                                                              np.linalg.norm(ref["dp"][:n]))
    cycle = None
    if not smoke:
        res, run, wall, rss = R.ibsolve(flow_scene("mitral", 4, nets, grids[0], CYCLE_END, every),
                                        f"dynamic_mitral_{grids[0][0]}_cycle", repeats=0, threads=threads)
        cycle = _row(grids[0], run, wall, rss, res)
        cycle["threads"] = run["threads"]
        cycle["points"] = run["points"]
        h_mm = 1e3 * 0.08 / grids[0][0]
        matched = valve_networks(R.run, R.tools, R.work / f"dynamic_mitral_housing_{h_mm / 2:g}mm", "mitral",
                                 housing_mesh_size=h_mm / 2)
        res, run, wall, rss = R.ibsolve(flow_scene("mitral", 4, matched, grids[0], CYCLE_END, every),
                                        f"dynamic_mitral_{grids[0][0]}_cycle_matched_housing", repeats=0, threads=threads)
        cycle["matched"] = _row(grids[0], run, wall, rss, res)
        cycle["matched"].update(threads=run["threads"], points=run["points"], housing_mesh_size=h_mm / 2)
    return rows, cycle, {"end": end, "every": every, "reference": ref["grid"], "default": DEFAULT_GRID, "points": points}


def check(rows):
    """Smoke checks: every run completed and produced a pressure-drop series."""
    msgs = []
    for r in rows:
        print(f"check: dynamic mitral {'x'.join(map(str, r['grid']))}: {r['status']}, {r['steps']} steps, "
              f"peak dp {r['peak']:.3f} mmHg at {r['t_peak']:.4f} s")
        if r["status"] != "completed" or not math.isfinite(r["peak"]):
            msgs.append(f"dynamic mitral {r['grid']}: the run did not complete with a finite pressure drop")
    return msgs


def lines(rows, cycle, meta, fig_dir, rel, plot_front, fmt_g, when=None):
    """The report's section (also spliced alone into an existing report by --only dynamic-mitral)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    L = []
    w = L.append
    g = lambda grid: "×".join(map(str, grid))  # noqa: E731
    w(HEADING + "\n")
    if when:
        w(f"Measured {when}.\n")
    w(f"`examples/mitral/scene_flow4.json` ({meta['points']} fibre points: the as-meshed valve and its tethered "
      "housing; Eulerian penalty wall; `\"dt\": \"auto\"`), its networks made as `examples/mitral/run.sh` makes "
      f"them and the same on every grid, run to {meta['end']:g} s"
      f"{' (past the flow peak at 0.14 s)' if meta['end'] > 0.14 else ''} without snapshots, one thread, one run each, FFTW `measure` plans. Errors against the finest grid "
      f"({g(meta['reference'])}): **peak error** of the largest pressure drop across the valve, **series "
      f"error** the relative L2 error of the whole pressure-drop series (output every {1e3 * meta['every']:g} ms).\n")
    w("| grid | h [mm] | dt [µs] | steps | wall [s] | ms / step | FFT share | peak RSS [MiB] | peak dp [mmHg] "
      "(at t [s]) | opening [s] | peak error | series error |")
    w("| " + " | ".join(["---"] * 12) + " |")
    for r in rows:
        tag = " (default)" if r["grid"] == meta["default"] else ""
        tag += " (reference)" if r["grid"] == meta["reference"] else ""
        w(f"| {g(r['grid'])}{tag} | {1e3 * r['h']:.2f} | {1e6 * r['dt']:.2f} | {r['steps']} | {r['wall']:.0f} | "
          f"{r['ms_per_step']:.2f} | {100 * r['fft_share']:.0f} % | {r['rss']:.0f} | {r['peak']:.1f} "
          f"({r['t_peak']:.3f}) | {r['opening']:.4f} | {fmt_g(r['err'])} | {fmt_g(r['err_series'])} |")
    if cycle:
        w(f"\n**One whole cycle (0 to {CYCLE_END:g} s) at {g(cycle['grid'])}** (h = {1e3 * cycle['h']:.2f} mm, the "
          f"cell count of the paper's 64 × 32 × 32; paper: 9 CPU days), {cycle['threads']} thread(s): "
          f"**{cycle['wall']:.0f} s** "
          f"({cycle['wall'] / 60:.1f} min), {cycle['steps']} steps of {1e6 * cycle['dt']:.2f} µs, "
          f"{cycle['ms_per_step']:.2f} ms per step; peak dp {cycle['peak']:.1f} mmHg at {cycle['t_peak']:.3f} s, "
          f"opening at {cycle['opening']:.4f} s. The issue's goal is 5 minutes on 2 cores.")
        m = cycle.get("matched")
        if m:
            w(f"\nThe same cycle with the housing meshed for that grid (mesh_size {m['housing_mesh_size']:g} mm = h/2; "
              f"{m['points']} fibre points instead of {cycle['points']}), {m['threads']} thread(s): **{m['wall']:.0f} s** "
              f"({m['wall'] / 60:.1f} min, {cycle['wall'] / m['wall']:.1f}× faster), {m['steps']} steps of "
              f"{1e6 * m['dt']:.2f} µs, {m['ms_per_step']:.2f} ms per step; peak dp {m['peak']:.1f} mmHg at "
              f"{m['t_peak']:.3f} s ({100 * (m['peak'] / cycle['peak'] - 1):+.0f} % against the example's networks), "
              f"opening at {m['opening']:.4f} s.")
    plotted = [r for r in rows if math.isfinite(r["err"])]
    fig = fig_dir / "cases_dynamic_mitral.png"
    if plotted:
        fig_dir.mkdir(parents=True, exist_ok=True)
        f, axes = plt.subplots(1, 3, figsize=(14, 4))
        for ax, key, title in ((axes[0], "err", "peak dp error"), (axes[1], "err_series", "dp series error")):
            plot_front(ax, plotted, key, lambda r: r["grid"] == meta["default"], lambda r: "grid",
                       lambda _: "fluid grid", f"dynamic mitral, flow 4: {title}", note=lambda r: g(r["grid"]))
            ax.set_ylabel(f"relative {title} vs {g(meta['reference'])}")
        for r in rows:
            axes[2].plot(r["t"], r["dp"], label=g(r["grid"]), lw=1)
        axes[2].set_xlabel("t [s]")
        axes[2].set_ylabel("dp across the valve [mmHg]")
        axes[2].set_title("pressure drop against time", fontsize=10)
        axes[2].grid(True, alpha=0.3)
        axes[2].legend(fontsize=7)
        w(save_figure(f, fig, rel, "dynamic mitral valve: error against wall time"))
    w("")
    return L
