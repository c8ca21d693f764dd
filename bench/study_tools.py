"""Small pieces the whole-case study scripts in bench/ share (bending_study.py,
orientation_study.py, mitral_opening.py, flow_study.py, the valve cases of cases.py)."""
from __future__ import annotations

import csv
import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
PA_PER_MMHG = 133.322387415


def run(cmd, log) -> float:
    """Runs cmd with stdout and stderr into the file log; exits naming the script, the command
    and the log when it fails. Returns the wall time in seconds."""
    t0 = time.monotonic()
    with open(log, "w") as f:
        r = subprocess.run([str(c) for c in cmd], stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        sys.exit(f"{Path(sys.argv[0]).stem}: {' '.join(map(str, cmd))} failed (exit {r.returncode}); see {log}")
    return time.monotonic() - t0


def read_frame(path) -> tuple[float, np.ndarray]:
    """One frame file of ibsolve (docs/frame-format.md): (simulated time [s], N x 3 positions [m])."""
    t = float(np.fromfile(path, dtype="<f8", count=1, offset=32)[0])
    return t, np.fromfile(path, dtype="<f8", offset=64).reshape(-1, 3)


def valve_networks(run, tools, work, example, housing_mesh_size=0.55, valve_config=None) -> dict:
    """The valve and housing networks of examples/EXAMPLE's flow scenes, made as
    examples/valve_cases.sh (dynamic_meshes) makes them: the valve at mesh_size 0.8 mm and the
    housing at 0.55 mm (or housing_mesh_size [mm]), both with a 2.5 mm gap, fibregen with the
    example's configs (the valve's gap check at the scenes' h = 80 mm / 72), or the valve with
    the fibregen config valve_config (a path) instead. run(cmd, log) runs a tool. Kept in work/
    once made (give another work/ for another housing size or valve config)."""
    valve_config = Path(valve_config).resolve() if valve_config else ROOT / "examples" / example / "fibregen_valve.json"
    meshes = {"valve": (f"{example}_valve.geo", 0.8, valve_config, ["--grid-spacing", 0.08 / 72]),
              "housing": (f"{example}_housing.geo", housing_mesh_size, ROOT / "examples" / example / "fibregen_housing.json", [])}
    work = Path(work)
    work.mkdir(parents=True, exist_ok=True)
    nets = {}
    for name, (geo, size, config, extra) in meshes.items():
        net = work / f"{name}.json"
        if not net.exists():
            msh = work / f"{name}.msh"
            run(["gmsh", "-2", ROOT / "geometry" / geo, "-setnumber", "mesh_size", size, "-setnumber", "gap", 2.5,
                 "-format", "msh41", "-o", msh], work / f"gmsh_{name}.log")
            run([Path(tools) / "fibregen", msh, "--config", config, "--output", net,
                 "--quiet", *extra], work / f"fibregen_{name}.log")
        nets[name] = net
    return nets


def flow_scene(example, flow, nets, grid=None, end=None, output_every=None, snapshots=False) -> dict:
    """examples/EXAMPLE/scene_flowN.json with the given networks (absolute paths), and the grid,
    end time and output interval where given; without snapshots unless asked."""
    sc = json.loads((ROOT / "examples" / example / f"scene_flow{flow}.json").read_text())
    sc["structures"][0]["network"] = str(nets["valve"])
    sc["structures"][1]["network"] = str(nets["housing"])
    if grid is not None:
        sc["fluid"]["grid"] = list(grid)
    if end is not None:
        sc["time"]["end"] = end
    if output_every is not None:
        sc["time"]["output_every"] = output_every
    if not snapshots:
        sc.pop("snapshots", None)
    sc["flow"]["waveform"] = str(ROOT / "examples" / example / sc["flow"]["waveform"])
    return sc


def valve_probes(results) -> dict:
    """probes.csv of a valve-in-tube run: time [s], dp [mmHg] (probe dp_valve), flow [L/min]
    (probe flow) and orifice area [m^2] (probe orifice_area), as arrays."""
    with open(Path(results) / "probes.csv") as f:
        rows = list(csv.DictReader(f))
    col = lambda name: np.array([float(r[name]) for r in rows])  # noqa: E731
    return {"t": col("time"), "dp": col("dp_valve") / PA_PER_MMHG, "flow": col("flow") * 6e4,
            "area": col("orifice_area")}


def valve_crossings(t, area, fraction=0.1) -> tuple[list[float], list[float]]:
    """Opening and closing times [s] of an orifice-area series: its upward and downward
    crossings of min + fraction (max - min), linearly interpolated (the rule of ibsolve and
    ibpost, libfibregen/post/valve_crossings.hpp)."""
    thr = area.min() + fraction * (area.max() - area.min())
    if not area.max() > area.min():
        return [], []
    opening, closing = [], []
    for i in range(1, len(area)):
        was, now = area[i - 1] > thr, area[i] > thr
        if was != now:
            w = (thr - area[i - 1]) / (area[i] - area[i - 1])
            (opening if now else closing).append(float(t[i - 1] + w * (t[i] - t[i - 1])))
    return opening, closing


def opening_time(t, area, fraction=0.1) -> float:
    """The first opening time [s] (valve_crossings), NaN if none."""
    opening, _ = valve_crossings(t, area, fraction)
    return opening[0] if opening else float("nan")


def save_figure(fig, path, rel, alt) -> str:
    """Saves a matplotlib figure to path (110 dpi), closes it, and returns the report's markdown
    line for it; rel is the figures folder relative to the report."""
    import matplotlib.pyplot as plt
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return f"\n![{alt}]({rel}/{Path(path).name})\n"
