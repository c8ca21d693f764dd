#!/usr/bin/python3
"""Input fuzzing of ibsolve and fibregen: nothing a user writes in a scene or a config may crash them.

Builds a small clamped membrane (gmsh + fibregen), writes a dynamic and a static scene for it,
then runs ibsolve (--stop-after 2) on scenes with one random change each: a key deleted, or a
value replaced by a number out of range, a wrong type, an empty array or object. Every run must
end with exit code 0 or 1 (never a signal, never a hang), a failure must say what went wrong
on stderr, and a failed run must leave either no results folder or a complete run.json that
says it failed (no half-written output). Then the same for fibregen's config (--config-runs):
exit 0 or 1, a message on stderr, and no network file after a failure; and for ibpost
(--post-runs) on a results folder whose run.json is mutated or one of whose frame files is cut
short or has a byte changed: exit 0 or 1, a message on stderr, no post folder after a failure;
and ibsolve on a static scene started from that folder (static.start_from), likewise.

    tests/tools/scene_fuzz.py --tools build/tools --work /tmp/fuzz --runs 120 --config-runs 60 --seed 1
"""
import argparse
import copy
import json
import random
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

VALUES = [-1, 0, 1e300, -1e300, 1e-300, 3, 2**40, "text", "", [], {}, None, True, [1, 2], [0, 0, 0]]


CONFIG = {"unit": "mm", "mesh_size": 2.0, "surfaces": {"leaflet": {"E": 5.4e6, "thickness": 1e-4, "bending": 1.0}},
          "tethers": {"clamp": {"stiffness": 1e4}}}


def build_network(tools: Path, work: Path) -> Path:
    msh, cfg, net = work / "square.msh", work / "fibregen.json", work / "square.json"
    subprocess.run(["gmsh", "-2", ROOT / "geometry" / "membrane_square.geo", "-setnumber", "mesh_size", "2",
                    "-format", "msh41", "-o", msh], check=True, capture_output=True)
    cfg.write_text(json.dumps(CONFIG))
    subprocess.run([tools / "fibregen", msh, "--config", cfg, "--output", net, "--quiet"], check=True)
    return net


def judge(cmd, leftover, names):
    """Runs cmd; returns (what is wrong or None, whether it failed cleanly, stderr). A failure
    must say why on stderr, naming one of the files `names`; leftover() says what a failed run
    left behind that it should not have (None if nothing)."""
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        return "no exit within 120 s", False, ""
    if r.returncode not in (0, 1):
        return f"exit code {r.returncode}", False, r.stderr
    if r.returncode == 0:
        return None, False, r.stderr
    if not r.stderr.strip():
        return "exit 1 with nothing on stderr", True, r.stderr
    if not any(str(n) in r.stderr for n in names):
        return "the message names none of the input files", True, r.stderr
    return leftover(), True, r.stderr


def report(bad, kind, run, change, why, stderr):
    if why:
        bad.append(f"{kind} {change}: {why}; stderr: {stderr.strip()[-300:]}")
    elif run % 20 == 0:
        last = (stderr.strip().splitlines() or ["(no message)"])[-1]
        print(f"{kind} {run:3d}: {change}: {last[:150]}")


def fuzz_config(tools: Path, work: Path, runs: int, rng) -> list:
    """fibregen on mutated configs: the problems found (empty if none)."""
    bad, refused = [], 0
    for run in range(runs):
        cfg, change = mutate(CONFIG, rng)
        file, net = work / "config.json", work / "fuzz_net.json"
        file.write_text(json.dumps(cfg))
        net.unlink(missing_ok=True)
        why, clean, err = judge([tools / "fibregen", work / "square.msh", "--config", file, "--output", net, "--quiet"],
                                lambda: "a network file written by a failed run" if net.exists() else None, [file])
        refused += clean
        report(bad, "config", run, change, why, err)
    print(f"{runs} mutated fibregen configs: {runs - refused} built, {refused} refused, {len(bad)} bad")
    return bad


def fuzz_post(tools: Path, work: Path, net: Path, base_scene, runs: int, rng) -> list:
    """ibpost on a results folder with its run.json mutated or a frame file damaged: the
    problems found (empty if none). A failure must leave no post folder."""
    good = work / "post_base"
    file = work / "post_scene.json"
    file.write_text(json.dumps(base_scene))
    subprocess.run([tools / "ibsolve", file, "-o", good, "-q", "--wisdom", "none", "--fft-planning", "estimate"],
                   check=True, capture_output=True)
    run_json = json.loads((good / "run.json").read_text())
    frames = sorted((good / "frames").glob("frame_*.bin"))
    bad, refused, started_refused = [], 0, 0
    static_scene = scenes(net)[1]
    for run in range(runs):
        res = work / "post_results"
        shutil.rmtree(res, ignore_errors=True)
        shutil.copytree(good, res)
        if run % 2 == 0:
            mutated, change = mutate(run_json, rng)
            (res / "run.json").write_text(json.dumps(mutated))
            change = "run.json " + change
        else:
            frame = res / "frames" / rng.choice(frames).name
            data = bytearray(frame.read_bytes())
            where = rng.randrange(len(data))
            if rng.random() < 0.5:
                data = data[:where]
                change = f"{frame.name} cut to {where} bytes"
            else:
                data[where] = rng.randrange(256)
                change = f"{frame.name} byte {where} changed"
            frame.write_bytes(bytes(data))
        post = work / "post_out"
        shutil.rmtree(post, ignore_errors=True)
        why, clean, err = judge([tools / "ibpost", net, res, "--frames", "all", "--no-plots", "-o", post, "-q"],
                                lambda: "a post folder written by a failed run" if post.exists() else None, [res, net])
        refused += clean
        report(bad, "post", run, change, why, err)
        # the same damaged folder as a static start (static.start_from): refused cleanly too
        start_scene = copy.deepcopy(static_scene)
        start_scene["static"]["start_from"] = str(res)
        start_file, start_out = work / "start_scene.json", work / "start_out"
        start_file.write_text(json.dumps(start_scene))
        shutil.rmtree(start_out, ignore_errors=True)
        why, clean, err = judge([tools / "ibsolve", start_file, "-o", start_out, "-q"],
                                lambda: failed_run_leftover(start_out), [start_file])
        started_refused += clean
        report(bad, "start_from", run, change, why, err)
    print(f"{runs} damaged results folders: {runs - refused} processed, {refused} refused, {len(bad)} bad; "
          f"as static starts: {runs - started_refused} ran, {started_refused} refused")
    return bad


def scenes(net: Path) -> list:
    structure = {"network": str(net), "translate": [0.008, 0.008, 0.008]}
    load = {"type": "pressure", "region": "leaflet", "value": 100, "ramp": 1e-4, "side": "along-normal"}
    dynamic = {"structures": [structure], "loads": [load],
               "fluid": {"density": 1000, "viscosity": 1e-3, "box": [0.016, 0.016, 0.016], "grid": [16, 16, 16]},
               "time": {"dt": 1e-5, "end": 1e-4, "output_every": 5e-5}, "kernel": "ib4",
               "probes": [{"name": "p", "type": "pressure", "at": [0.008, 0.008, 0.01]},
                          {"name": "u", "type": "velocity", "at": [0.008, 0.008, 0.01]}],
               "snapshots": {"every": 5e-5, "fields": ["velocity"]}}
    static = {"mode": "static", "structures": [structure], "loads": [dict(load, value=16000, ramp=1.0)],
              "static": {"method": "ptc", "ptc_iterations": 5}}
    return [dynamic, static]


def places(o, path=()):
    if path:
        yield path
    items = o.items() if isinstance(o, dict) else enumerate(o) if isinstance(o, list) else []
    for k, v in items:
        yield from places(v, path + (k,))


def mutate(scene, rng):
    s = copy.deepcopy(scene)
    path = rng.choice(list(places(s)))
    parent = s
    for k in path[:-1]:
        parent = parent[k]
    key = path[-1]
    if isinstance(parent, dict) and rng.random() < 0.3:
        del parent[key]
        return s, f"deleted {'.'.join(map(str, path))}"
    value = rng.choice(VALUES)
    parent[key] = value
    return s, f"{'.'.join(map(str, path))} = {json.dumps(value)}"


def failed_run_leftover(out: Path):
    """A failed ibsolve run may leave a results folder only with a run.json that says so."""
    if not out.exists():
        return None
    try:
        status = json.loads((out / "run.json").read_text()).get("status")
    except (OSError, ValueError):
        status = None
    return None if status == "failed" else f"a results folder without a run.json that says it failed ({status})"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tools", type=Path, required=True)
    ap.add_argument("--work", type=Path, required=True)
    ap.add_argument("--runs", type=int, default=120)
    ap.add_argument("--config-runs", type=int, default=0)
    ap.add_argument("--post-runs", type=int, default=0)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    a.work.mkdir(parents=True)
    rng = random.Random(a.seed)
    net = build_network(a.tools, a.work)
    bases = scenes(net)
    bad, failed = [], 0
    for run in range(a.runs):
        scene, change = mutate(bases[run % len(bases)], rng)
        file, out = a.work / "scene.json", a.work / "results"
        file.write_text(json.dumps(scene))
        shutil.rmtree(out, ignore_errors=True)
        cmd = [a.tools / "ibsolve", file, "-o", out, "-q", "--stop-after", "2", "--wisdom", "none",
               "--fft-planning", "estimate"]
        why, clean, err = judge(cmd, lambda: failed_run_leftover(out), [file])
        failed += clean
        report(bad, "scene", run, change, why, err)
    print(f"{a.runs} mutated scenes: {a.runs - failed} ran, {failed} refused or failed cleanly, {len(bad)} bad")
    bad += fuzz_config(a.tools, a.work, a.config_runs, rng)
    if a.post_runs:
        bad += fuzz_post(a.tools, a.work, net, bases[0], a.post_runs, rng)
    for b in bad:
        print("BAD", b)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
