#!/usr/bin/python3
"""ibplot: the PNG pictures of ibpost (docs/ibpost.md), so results can be looked at without
ParaView. ibpost runs it with Debian's /usr/bin/python3 (python3-numpy, python3-matplotlib;
the pyenv python3 on PATH lacks them). Uses matplotlib's Agg backend: no display needed.

  ibplot.py valve  --quads Q.npy --values V.npy --label TEXT [--time T] --out valve.png
  ibplot.py probes --csv probes.csv [--dp dp_valve] [--flow flow] --out probes.png
  ibplot.py slice  --speed S.npy --trace T.npy --extent u0,u1,v0,v1 --axes x,z --out jet.png
  ibplot.py batch  JOBS.txt      one of the above per line (a JSON list of its arguments)

ibpost uses `batch`: one Python start-up with the matplotlib imports (about 1 s on a shared
2-core VM) instead of one per picture. A failing picture of a batch does not stop the others;
the exit status is 1 if any failed.

Q.npy: (#elements, 4, 3) rebuilt quad nodes [m]; V.npy: (#elements,) one value per quad.
S.npy: (nv, nu) speed [m/s] on a grid plane; T.npy: (#segments, 4) valve trace (u_a, v_a,
u_b, v_b) [m] in the same plane. Lengths are drawn in mm.
"""
import argparse
import json
import sys
import traceback

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

MM = 1e3  # m -> mm for the axes


def plot_valve(args):
    quads = np.load(args.quads) * MM
    values = np.load(args.values)
    if quads.ndim != 3 or quads.shape[1:] != (4, 3) or len(values) != len(quads):
        sys.exit(f"ibplot valve: quads {quads.shape} and values {values.shape} do not match")
    fig = plt.figure(figsize=(8, 6.5))
    ax = fig.add_subplot(projection="3d")
    finite = values[np.isfinite(values)]
    vmin, vmax = (finite.min(), finite.max()) if finite.size else (0.0, 1.0)
    if vmax - vmin <= 1e-9 * max(abs(vmin), abs(vmax), 1e-300):  # uniform up to rounding
        centre, half = (vmin + vmax) / 2, max(1e-3 * abs(vmin + vmax) / 2, 1e-12)
        vmin, vmax = centre - half, centre + half
    norm = matplotlib.colors.Normalize(vmin, vmax)
    cmap = matplotlib.colormaps["viridis"]
    poly = Poly3DCollection(quads, facecolors=cmap(norm(values)), edgecolors="k",
                            linewidths=0.05 if len(quads) > 2000 else 0.3)
    ax.add_collection3d(poly)
    lo, hi = quads.reshape(-1, 3).min(axis=0), quads.reshape(-1, 3).max(axis=0)
    centre, half = (lo + hi) / 2, max((hi - lo).max() / 2, 1e-9)
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_zlabel("z [mm]")
    sm = matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(sm, ax=ax, shrink=0.7, label=args.label)
    title = f"{args.label}: max {vmax:.4g}"
    if args.time is not None:
        title += f"  (t = {args.time} s)"
    ax.set_title(title)
    fig.savefig(args.out, dpi=130, bbox_inches="tight")


def plot_probes(args):
    with open(args.csv) as f:
        names = [n.strip() for n in f.readline().strip().split(",")]
    data = np.loadtxt(args.csv, delimiter=",", skiprows=1, ndmin=2)
    if data.shape[0] == 0:
        sys.exit(f"ibplot probes: {args.csv} has no rows")
    t = data[:, 0]
    wanted = [(args.dp, "pressure difference [mmHg]", 1 / 133.322),
              (args.flow, "flow [ml/s]", 1e6)]
    panels = [(data[:, names.index(n)] * scale, label) for n, label, scale in wanted if n in names]
    if not panels:  # none of the valve probes: show every column as it is
        panels = [(data[:, i], names[i]) for i in range(1, len(names))]
    if not panels:
        sys.exit(f"ibplot probes: {args.csv} has no probe columns")
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(8, 2.6 * len(panels)), squeeze=False)
    for ax, (y, label) in zip(axes[:, 0], panels):
        ax.plot(t, y, lw=1.2)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(args.out, dpi=130)


def plot_slice(args):
    speed = np.load(args.speed)
    trace = np.load(args.trace) * MM
    u0, u1, v0, v1 = (float(x) * MM for x in args.extent.split(","))
    ua, va = args.axes.split(",")
    fig, ax = plt.subplots(figsize=(7, 7))
    im = ax.imshow(speed, origin="lower", extent=(u0, u1, v0, v1), cmap="jet", interpolation="bilinear")
    if len(trace):
        ax.add_collection(LineCollection(trace.reshape(-1, 2, 2), colors="w", linewidths=1.5))
    ax.set_xlabel(f"{ua} [mm]")
    ax.set_ylabel(f"{va} [mm]")
    ax.set_aspect("equal")
    ax.set_title(args.title)
    fig.colorbar(im, ax=ax, shrink=0.8, label="|u| [m/s]")
    fig.savefig(args.out, dpi=130, bbox_inches="tight")


def parser():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    v = sub.add_parser("valve", help="deformed valve coloured by a per-element value")
    v.add_argument("--quads", required=True)
    v.add_argument("--values", required=True)
    v.add_argument("--label", default="value")
    v.add_argument("--time")
    v.add_argument("--out", required=True)
    pr = sub.add_parser("probes", help="probe time series")
    pr.add_argument("--csv", required=True)
    pr.add_argument("--dp", default="dp_valve")
    pr.add_argument("--flow", default="flow")
    pr.add_argument("--out", required=True)
    s = sub.add_parser("slice", help="speed on a plane through the tube axis with the valve's trace")
    s.add_argument("--speed", required=True)
    s.add_argument("--trace", required=True)
    s.add_argument("--extent", required=True)
    s.add_argument("--axes", default="x,z")
    s.add_argument("--title", default="")
    s.add_argument("--out", required=True)
    b = sub.add_parser("batch", help="several pictures in one process: a JSON list of arguments per line")
    b.add_argument("jobs")
    return p


PLOTS = {"valve": plot_valve, "probes": plot_probes, "slice": plot_slice}


def run_batch(p, jobs_file):
    failed = 0
    for n, line in enumerate(open(jobs_file), 1):
        if not line.strip():
            continue
        try:
            args = p.parse_args(json.loads(line))
            if args.command == "batch":
                raise ValueError("a batch inside a batch")
            PLOTS[args.command](args)
        except (Exception, SystemExit) as e:  # argparse and sys.exit raise SystemExit
            failed += 1
            detail = traceback.format_exc() if isinstance(e, Exception) else str(e)
            print(f"ibplot batch: {jobs_file} line {n} failed: {detail}", file=sys.stderr)
        finally:
            plt.close("all")
    return 1 if failed else 0


def main():
    p = parser()
    args = p.parse_args()
    if args.command == "batch":
        sys.exit(run_batch(p, args.jobs))
    PLOTS[args.command](args)


if __name__ == "__main__":
    main()
