#!/usr/bin/python3
"""Can the mitral valve's structure open at all? The valve alone under an opening pressure.

Meshes geometry/mitral_valve.geo at the dynamic scene's resolution (mesh_size 0.8 mm, gap
2.5 mm, fibregen's --grid-spacing of the 72 x 72 x 144 tube grid) for several geometry
variants, and solves each in mode "static" (examples/mitral/scene_static.json: structure
only, PTC, tension-only springs, leaflet contact) with a uniform pressure on both leaflets
from the atrial side ("side": "against-normal", the opposite of the closing load). No fluid:
if a leaflet stays shut here, what holds it is the structure, not the flow. Prints a
markdown table per variant and pressure: the free edges' centre points (network frame: the
D's straight side at y = -8.1 mm, its arc's apex at y = 10.9 mm), the open area of the D
projected along the axis (closed: the gap between the free edges, ~95 mm^2; the whole D:
pi a b / 2 = 388 mm^2), the posterior leaflet's circumferential strain, the posterior chords'
tension, the solve's status and wall time. docs/validation.md, "Why the flow-4 mitral valve does not
open", holds a run.

    bench/mitral_static_opening.py [--tools build/tools] [--work /tmp/mso] [--pressures 500 2000]
"""
import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from mitral_opening import centre_point, chord_tensions, fibre_strains, free_edge_points, open_area
from study_tools import read_frame, run

ROOT = Path(__file__).resolve().parent.parent
MITRAL = ROOT / "examples" / "mitral"
D_SHAPE = (0.013, 0.019)  # mitral_valve.geo's half_width a and depth b [m]

# name: (what it is, gmsh -setnumber overrides on top of mesh_size 0.8, gap 2.5)
VARIANTS = {
    "as meshed": ("the shipped geometry", {}),
    "pleats 2.5 mm": ("scallop_depth 2.5 (every posterior circumferential line 1.00-1.03 x its annulus arc)",
                      {"scallop_depth": 2.5}),
    "pleats 4 mm": ("scallop_depth 4", {"scallop_depth": 4}),
    "papillary z 35 mm": ("as meshed, papillary points 10 mm further downstream (longer chords)",
                          {"papillary_1_z": 35, "papillary_2_z": 35}),
    "coaptation 0.5": ("as meshed, coaptation_ratio 0.5 (a deeper posterior leaflet)", {"coaptation_ratio": 0.5}),
}


def build_network(tools: Path, work: Path, tag: str, numbers: dict) -> Path:
    msh, net = work / f"{tag}.msh", work / f"{tag}.json"
    args = ["gmsh", "-2", ROOT / "geometry" / "mitral_valve.geo", "-format", "msh41", "-o", msh]
    for k, v in {"mesh_size": 0.8, "gap": 2.5, **numbers}.items():
        args[2:2] = ["-setnumber", k, str(v)]
    run(args, work / f"{tag}.gmsh.log")
    run([tools / "fibregen", msh, "--config", MITRAL / "fibregen_valve.json", "-o", net,
         "--grid-spacing", "1.1111e-3"], work / f"{tag}.fibregen.log")
    return net


def solve(tools: Path, work: Path, net: Path, pressure: float, tag: str) -> tuple[Path, float, str]:
    scene = json.loads((MITRAL / "scene_static.json").read_text())
    scene["description"] = f"opening check: {net.name} under {pressure} Pa from the atrial side"
    scene["structures"][0]["network"] = str(net)
    for load in scene["loads"]:
        load["value"], load["side"] = pressure, "against-normal"
    path = work / f"scene_{tag}.json"
    path.write_text(json.dumps(scene, indent=1))
    out = work / f"run_{tag}"
    t0 = time.monotonic()
    log = work / f"{tag}.ibsolve.log"
    with open(log, "w") as f:  # a solve that stops short exits non-zero: reported, not fatal
        subprocess.run([str(tools / "ibsolve"), str(path), "-o", str(out), "-q", "--threads", "1"],
                       stdout=f, stderr=subprocess.STDOUT)
    status = json.loads((out / "run.json").read_text()).get("status", "?") if (out / "run.json").exists() else "failed"
    return out, time.monotonic() - t0, status


def measure(net_path: Path, out: Path, shift: np.ndarray) -> dict:
    net = json.loads(net_path.read_text())
    x0 = np.array(net["points"])
    elements = np.array([e["points"] for e in net["elements"]])
    region = np.array([e["region"] for e in net["elements"]])
    names = [r["name"] for r in net["regions"]]
    _, x = read_frame(sorted((out / "frames").glob("*.bin"))[-1])
    x = x[: len(x0)] - shift
    fe, point_region = free_edge_points(net)
    row = {"area": open_area(x, elements, *D_SHAPE) * 1e6}
    for r, name in enumerate(names):
        e = fe[point_region[fe] == r]
        c = centre_point(e, x0)
        row[name] = (x0[c, 1] * 1e3, x[c, 1] * 1e3, x[c, 2] * 1e3)
    post = region == names.index("posterior")
    circ, _ = fibre_strains(x0, x, elements)
    row["circ"] = circ[post].mean()
    tension = chord_tensions(net, x)
    row["chords"] = max(0.0, max(tension[len(tension) // 2:]))  # the posterior half
    return row


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tools", type=Path, default=ROOT / "build" / "tools")
    ap.add_argument("--work", type=Path, default=Path("/tmp/mitral_static_opening"))
    ap.add_argument("--pressures", type=float, nargs="+", default=[500.0, 2000.0])
    ap.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=list(VARIANTS))
    a = ap.parse_args()
    for tool in ("fibregen", "ibsolve"):
        if not (a.tools / tool).exists():
            sys.exit(f"mitral_static_opening: {a.tools / tool} not found (build first, or --tools DIR)")
    a.work.mkdir(parents=True, exist_ok=True)
    shift = np.array(json.loads((MITRAL / "scene_static.json").read_text())["structures"][0]["translate"])

    print("| variant | pressure [Pa] | anterior free-edge centre y [mm] | posterior free-edge centre y, z [mm] "
          "| open area of the D [mm²] | posterior circ. strain (mean) | posterior chord tension [N] | status | wall [s] |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for v in a.variants:
        tag = v.replace(" ", "_").replace(".", "")
        net = build_network(a.tools, a.work, tag, VARIANTS[v][1])
        for p in a.pressures:
            out, wall, status = solve(a.tools, a.work, net, p, f"{tag}_{p:g}")
            if status != "completed":
                print(f"| {v} | {p:g} | | | | | | {status} | {wall:.0f} |", flush=True)
                continue
            m = measure(net, out, shift)
            an, po = m["anterior"], m["posterior"]
            print(f"| {v} | {p:g} | {an[0]:.1f} → {an[1]:.1f} | {po[0]:.1f} → {po[1]:.1f}, {po[2]:.1f} | "
                  f"{m['area']:.0f} | {m['circ']:.3f} | {m['chords']:.3f} | {status} | {wall:.0f} |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
