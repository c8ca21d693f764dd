"""Whole-case benchmark of issue 9, for bench/cases.py: the static mitral valve (structure only,
mode "static", examples/mitral/scene_static.json: 16 kPa closing pressure, PTC with
tension-only springs and smooth contact) at several mesh sizes, run time against error.

The structure-only solve has no fluid grid, kernel or time step: its one resolution knob is
the leaflet mesh (gmsh's mesh_size on geometry/mitral_valve.geo, then fibregen with the
example's config). No exact answer is known, so the errors are against the finest mesh run:

  displacement  max |u| over the valve, and |u| of each leaflet's free-edge centre point
                (the material point of the free edge nearest the mirror plane x = 0, as
                bench/mitral_opening.py; the paper reports 1.6 mm at the posterior centre)
  strain        the 99th percentile of the first principal (engineering) strain of the
                elements of each leaflet (ibpost's elements.csv); the maximum itself sits
                in one element at the annulus and is reported, not used as an error

The headline error of a run is the largest relative error of its displacement metrics; the
strain error is the largest relative error of the two p99 strains. An error against a
finite reference understates the true error of the runs next to it, most for the run just
coarser than the reference.
"""
from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np

from mitral_opening import centre_point, free_edge_points
from study_tools import read_frame, save_figure

ROOT = Path(__file__).resolve().parent.parent
HEADING = "## 4. The static mitral valve: run time against mesh size"
MESHES = [1.0, 0.7, 0.5, 0.35]   # mesh_size [mm] of the full run; the last is the reference
SMOKE_MESHES = [1.4, 1.0]
DEFAULT_MESH = 0.5               # examples/mitral/run.sh static
GAP_MM = 1.5                     # as the example's static network
STATIC_SPACING = 0.044 / 64      # the example's gap check: the static/quick box's grid spacing


def _network(R, mesh_mm):
    d = R.work / "static_mitral"
    d.mkdir(parents=True, exist_ok=True)
    net = d / f"valve_{mesh_mm:g}.json"
    if not net.exists():
        msh = d / f"valve_{mesh_mm:g}.msh"
        R.run(["gmsh", "-2", ROOT / "geometry/mitral_valve.geo", "-setnumber", "mesh_size", mesh_mm,
               "-setnumber", "gap", GAP_MM, "-format", "msh41", "-o", msh], d / f"gmsh_{mesh_mm:g}.log")
        R.run([R.tools / "fibregen", msh, "--config", ROOT / "examples/mitral/fibregen_valve.json", "--output", net,
               "--grid-spacing", STATIC_SPACING, "--quiet"], d / f"fibregen_{mesh_mm:g}.log")
    return net


def _metrics(net_file, results, post):
    net = json.loads(net_file.read_text())
    x0 = np.array(net["points"], dtype=float)
    x = read_frame(sorted((results / "frames").glob("frame_*.bin"))[-1])[1]
    x = x - np.asarray(json.loads((results / "run.json").read_text())["scene"]["structures"][0]["translate"])
    u = np.linalg.norm(x - x0, axis=1)
    names = [r["name"] for r in net["regions"]]
    free_edge, point_region = free_edge_points(net)
    element_region = np.array([e["region"] for e in net["elements"]])
    with open(post / "elements.csv") as f:
        strain = np.array([float(r["principal_eng_strain"]) for r in csv.DictReader(f)])
    m = {"max_u": float(u.max()), "leaflets": {}}
    for k, name in enumerate(names):
        fe = free_edge[point_region[free_edge] == k]
        if fe.size == 0:
            continue
        s = strain[element_region == k]
        m["leaflets"][name] = {"max_u": float(u[point_region == k].max()), "centre_u": float(u[centre_point(fe, x0)]),
                               "strain_max": float(s.max()), "strain_p99": float(np.percentile(s, 99))}
    return m


def run_case(R, smoke):
    """Runs the meshes (coarse to fine); returns (rows, meta). Each row: mesh, points, dof,
    wall, rss, PTC steps, converged, residual, metrics; errors against the finest row."""
    meshes = SMOKE_MESHES if smoke else MESHES
    template = json.loads((ROOT / "examples/mitral/scene_static.json").read_text())
    rows = []
    for mesh_mm in meshes:
        net = _network(R, mesh_mm)
        scene = json.loads(json.dumps(template))
        scene["description"] = f"static mitral valve, mesh_size {mesh_mm:g} mm (bench/cases.py)"
        scene["structures"][0]["network"] = str(net)
        res, run, wall, rss = R.ibsolve(scene, f"static_mitral_{mesh_mm:g}", repeats=0)
        post = res / "post"
        R.run([R.tools / "ibpost", net, res, "--output", post, "--no-plots", "--no-vtk", "--no-summary"],
              res.parent / "ibpost.log")
        st = run["static"]
        rows.append(dict(mesh=mesh_mm, points=run["points"], dof=3 * run["points"], wall=wall, rss=rss,
                         steps=st["iterations"], converged=st["converged"], residual=st["residual"],
                         m=_metrics(net, res, post)))
    ref = rows[-1]["m"]
    for r in rows:
        m = r["m"]
        disp = [abs(m["max_u"] - ref["max_u"]) / ref["max_u"]]
        strain = []
        for name, q in m["leaflets"].items():
            qr = ref["leaflets"][name]
            disp.append(abs(q["centre_u"] - qr["centre_u"]) / qr["centre_u"])
            strain.append(abs(q["strain_p99"] - qr["strain_p99"]) / qr["strain_p99"])
        is_ref = r is rows[-1]
        r["err"] = float("nan") if is_ref else max(disp)
        r["err_strain"] = float("nan") if is_ref else max(strain)
    return rows, {"reference": rows[-1]["mesh"], "default": DEFAULT_MESH}


def check(rows):
    """Smoke checks: every solve converged and the finer mesh has more points."""
    msgs = []
    for r in rows:
        print(f"check: static mitral {r['mesh']:g} mm: converged {r['converged']}, {r['steps']} PTC steps, "
              f"residual {r['residual']:.2e} N, max |u| {1e3 * r['m']['max_u']:.3f} mm")
        if not r["converged"]:
            msgs.append(f"static mitral {r['mesh']:g} mm: the solve did not converge")
    if not all(a["points"] < b["points"] for a, b in zip(rows, rows[1:])):
        msgs.append("static mitral: the finer mesh does not have more points")
    return msgs


def lines(rows, meta, fig_dir, rel, plot_front, fmt_g, when=None):
    """The report's section (also spliced alone into an existing report by --only static-mitral)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    L = []
    w = L.append
    w(HEADING + "\n")
    if when:
        w(f"Measured {when}.\n")
    w("`examples/mitral/scene_static.json` (mode `static`: the structure alone, 16 kPa on both leaflets, "
      "pseudo-transient continuation, tension-only springs, smooth contact) on `geometry/mitral_valve.geo` "
      f"meshed at mesh_size h (gap {GAP_MM} mm) and `fibregen --config examples/mitral/fibregen_valve.json`, one "
      "thread, one run each (the longest runs are minutes long; a solve's result does not change between runs). "
      "No fluid grid, kernel or time step takes part: the mesh is the one knob. Errors are relative, against "
      f"the finest mesh (h = {meta['reference']:g} mm): **displacement error** the largest of those of max |u| "
      "and of |u| at each leaflet's free-edge centre; **strain error** the larger of those of the leaflets' "
      "99th-percentile first principal strains (the maximum itself is one element at the annulus (docs/validation.md); "
      "shown, not used). The row next to the reference has its error understated by the reference's own.\n")
    names = list(rows[0]["m"]["leaflets"])
    w("| h [mm] | points (dof) | wall [s] | peak RSS [MiB] | PTC steps | ‖F‖ [N] | max \\|u\\| [mm] | " +
      " | ".join(f"{n} centre \\|u\\| [mm]" for n in names) + " | " +
      " | ".join(f"{n} strain p99 / max" for n in names) + " | displacement error | strain error |")
    w("| " + " | ".join(["---"] * (9 + 2 * len(names))) + " |")
    for r in rows:
        m = r["m"]
        star = " (default)" if r["mesh"] == meta["default"] else " (reference)" if r["mesh"] == meta["reference"] else ""
        w(f"| {r['mesh']:g}{star} | {r['points']} ({r['dof']}) | {r['wall']:.2f} | {r['rss']:.0f} | {r['steps']}"
          f"{'' if r['converged'] else ' (not converged)'} | {r['residual']:.1e} | {1e3 * m['max_u']:.3f} | " +
          " | ".join(f"{1e3 * m['leaflets'][n]['centre_u']:.3f}" for n in names) + " | " +
          " | ".join(f"{m['leaflets'][n]['strain_p99']:.3f} / {m['leaflets'][n]['strain_max']:.3f}" for n in names) +
          f" | {fmt_g(r['err'])} | {fmt_g(r['err_strain'])} |")
    pairs = [(a, b) for a, b in zip(rows, rows[1:-1]) if a["err"] > 0 and b["err"] > 0]
    if pairs:
        w("\nObserved order of the displacement error in h (between successive meshes, against the reference): " +
          ", ".join(f"{a['mesh']:g} → {b['mesh']:g} mm: {math.log(a['err'] / b['err']) / math.log(a['mesh'] / b['mesh']):.2f}"
                    for a, b in pairs) + ".")
    if len(rows) >= 2:
        a, b = rows[-2], rows[-1]
        w(f"\nCost against size: from {a['points']} to {b['points']} points ({b['points'] / a['points']:.1f}×) "
          f"the solve took {b['wall'] / a['wall']:.1f}× the time ({a['steps']} → {b['steps']} PTC steps).")
    fig = fig_dir / "cases_static_mitral.png"
    plotted = [r for r in rows if math.isfinite(r["err"])]
    if plotted:
        fig_dir.mkdir(parents=True, exist_ok=True)
        f, axes = plt.subplots(1, 2, figsize=(10, 4))
        for ax, key, title in ((axes[0], "err", "displacement error"), (axes[1], "err_strain", "strain error (p99)")):
            plot_front(ax, plotted, key, lambda r: r["mesh"] == meta["default"], lambda r: "mesh",
                       lambda g: "mesh_size h", f"static mitral valve: {title}", note=lambda r: f"{r['mesh']:g} mm")
            ax.set_ylabel(f"relative {title} vs h = {meta['reference']:g} mm")
        w(save_figure(f, fig, rel, "static mitral valve: error against wall time"))
    w("")
    return L
