#!/usr/bin/python3
"""Whole-case benchmarks of issue 9: run time against error, through the real tools.

Runs ibsolve (and gmsh + fibregen for the sphere and the valves) on three cases with a known
answer and two without (the mitral valve, static and dynamic: against its finest resolution),
and writes a markdown report with tables and log-log plots of error against wall time:

  1. Taylor-Green vortex (fluid only; exact solution u0 exp(-nu (kx^2 + ky^2) t)): the grid
     error from the velocity snapshot, and the error of the kernel-interpolated velocity at
     probe points; grid, dt and kernel varied.
  2. Laplace-law sphere (examples/sphere): p_in - p_out against the jump the membrane's own
     spring forces balance, sum F.n / (4 pi R^2) (as tests/libib/run/test_laplace_sphere);
     grid (with the mesh), kernel and dt varied.
  3. Clamped circular membrane at 16 kPa, modes "static" and "static-ib", against the
     axisymmetric large-deformation ODE of tests/libib/statics/membrane_reference.cpp
     (re-implemented here); the polar fibre net of the tests is written by this script.
  4. The static mitral valve (examples/mitral/scene_static.json, structure only) at several
     mesh sizes, against the finest (bench/case_static_mitral.py).
  5. The dynamic mitral valve at flow 4 (examples/mitral/scene_flow4.json): the pressure drop
     on several grids, against the finest, and one whole cycle at the paper's cell count
     (bench/case_dynamic_mitral.py; ~1 h of one core).

Extras: threads 1 vs 2, peak memory per grid cell and per fibre point, and skipping measured
on and off (convection, snapshots, pressure probes); fibregen's and ibpost's optional stages,
each on and off, on the mitral valve (examples/mitral).

    bench/cases.py                      full run: docs/benchmarks-cases.md, docs/figures/cases_*.png
    bench/cases.py --smoke --out DIR    tiny grids, few steps (< 60 s); checks, writes into DIR
    bench/cases.py --only stages        only the fibregen/ibpost stages: replaces that section
                                        of docs/benchmarks-cases.md, the rest stays as it is
    bench/cases.py --only static-mitral only case 4 (~2 min), likewise
    bench/cases.py --only dynamic-mitral only case 5 (~1 h), likewise

Every ibsolve run uses one thread (except the threads comparison), FFTW "measure" plans from
a wisdom file in the work folder (warmed once per grid before any timed run), and -q.
Wall time is the whole ibsolve process (reading the network, setup, steps, output).
"""
import argparse
import json
import math
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import case_dynamic_mitral
import case_static_mitral

ROOT = Path(__file__).resolve().parent.parent
KERNELS = ["ib4", "ib6", "bspline4", "ib3"]
TIME = Path("/usr/bin/time")


class Failure(Exception):
    pass


# ------------------------------------------------------------------------------------------
# running tools


class Runner:
    def __init__(self, tools, work, threads=1, verbose=True, once=False):
        self.once = once
        self.tools = Path(tools)
        self.work = Path(work)
        self.threads = threads
        self.verbose = verbose
        self.wisdom = self.work / "fftw-wisdom"
        self.planned = set()
        self.count = 0
        for t in ("ibsolve", "fibregen"):
            if not (self.tools / t).is_file():
                raise Failure(f"cases.py: {self.tools / t} not found (build it, or pass --tools DIR)")

    def run(self, cmd, log):
        """Runs cmd; returns (wall seconds, peak RSS of the process in MiB). Raises on failure.
        The peak RSS comes from /usr/bin/time (%M): a child's own rusage would report at least
        this Python process's size, which the child inherits through fork before its exec."""
        rss_file = Path(str(log) + ".rss")
        full = (["/usr/bin/time", "-f", "%M", "-o", str(rss_file)] if TIME.exists() else []) + [str(c) for c in cmd]
        with open(log, "w") as f:
            t0 = time.perf_counter()
            rc = subprocess.run(full, stdout=f, stderr=subprocess.STDOUT).returncode
            wall = time.perf_counter() - t0
        if rc != 0:
            raise Failure(f"cases.py: {' '.join(map(str, cmd))} exited {rc}; "
                          f"last lines of {log}:\n" + "".join(open(log).readlines()[-8:]))
        try:
            rss = float(rss_file.read_text().split()[-1]) / 1024.0
        except (OSError, ValueError, IndexError):
            rss = float("nan")
        return wall, rss

    def ibsolve(self, scene, name, threads=None, allow_fail=False, repeats=None):
        """Writes the scene, runs ibsolve; returns (results dir, run.json, wall, rss)."""
        d = self.work / "runs" / name
        if d.exists():
            shutil.rmtree(d)
        d.mkdir(parents=True)
        sf = d / "scene.json"
        sf.write_text(json.dumps(scene, indent=1))
        if scene.get("mode", "dynamic") != "static":
            self.plan(scene["fluid"]["grid"], threads or self.threads)
        res = d / "results"
        cmd = [self.tools / "ibsolve", sf, "-o", res, "-q", "-t", threads or self.threads,
               "--wisdom", self.wisdom]
        try:
            wall, rss = self.run(cmd, d / "log.txt")
            run = json.loads((res / "run.json").read_text())
            # Short runs are noisy on a shared machine: the best of 3 below 2 s, of 2 below 10 s
            # (the results are the same each time: same scene, threads and plans); the timings
            # reported from run.json are those of the fastest run.
            self.last_walls = [wall]
            extra = repeats if repeats is not None else (2 if wall < 2 else 1 if wall < 10 else 0)
            for _ in range(0 if self.once else extra):
                w2, r2 = self.run(cmd, d / "log.txt")
                self.last_walls.append(w2)
                rss = max(rss, r2)
                if w2 < wall:
                    wall, run = w2, json.loads((res / "run.json").read_text())
        except Failure:
            if not allow_fail:
                raise
            wall, rss = float("nan"), float("nan")
            run = json.loads((res / "run.json").read_text())
        self.count += 1
        if self.verbose:
            print(f"  {name}: {wall:.2f} s, {rss:.0f} MiB", flush=True)
        return res, run, wall, rss

    def plan(self, grid, threads):
        """FFTW plans for this grid go into the wisdom file before any timed run."""
        key = (tuple(grid), threads)
        if key in self.planned:
            return
        self.planned.add(key)
        d = self.work / "runs" / ("plan_" + "x".join(map(str, grid)) + f"_t{threads}")
        d.mkdir(parents=True, exist_ok=True)
        scene = {"fluid": {"grid": list(grid), "box": [g * 1e-3 for g in grid]},
                 "time": {"dt": 1e-6, "end": 1e-6}}
        (d / "scene.json").write_text(json.dumps(scene))
        self.run([self.tools / "ibsolve", d / "scene.json", "-o", d / "results", "-q", "-t", threads,
                  "--wisdom", self.wisdom], d / "log.txt")


def read_frame(path):
    b = Path(path).read_bytes()
    if b[:8] != b"IBFRAME1":
        raise Failure(f"{path}: not a frame file")
    X = np.frombuffer(b[64:], "<f8")
    return X.reshape(-1, 3)


def last_frame(results):
    frames = sorted((Path(results) / "frames").glob("frame_*.bin"))
    return read_frame(frames[-1])


def read_vti(path, name):
    """One array of an ibsolve snapshot (raw appended, UInt32 headers): shape (nz, ny, nx[, 3])."""
    b = Path(path).read_bytes()
    head = b[: b.index(b"<AppendedData")].decode()
    ext = head.split('WholeExtent="')[1].split('"')[0].split()
    nx, ny, nz = (int(ext[1]) + 1, int(ext[3]) + 1, int(ext[5]) + 1)
    arr = head.split(f'Name="{name}"')[1]
    off = int(arr.split('offset="')[1].split('"')[0])
    start = b.index(b"_", b.index(b"<AppendedData")) + 1 + off
    nbytes = int(np.frombuffer(b[start:start + 4], "<u4")[0])
    data = np.frombuffer(b[start + 4:start + 4 + nbytes], "<f8")
    return data.reshape(nz, ny, nx, -1).squeeze(-1) if data.size == nx * ny * nz else data.reshape(nz, ny, nx, 3)


def read_vti_velocity(path):
    return read_vti(path, "velocity")


def read_probes(results):
    lines = (Path(results) / "probes.csv").read_text().split("\n")
    names = lines[0].split(",")
    rows = [list(map(float, l.split(","))) for l in lines[1:] if l.strip()]
    return {n: np.array([r[i] for r in rows]) for i, n in enumerate(names)}


# ------------------------------------------------------------------------------------------
# case 1: Taylor-Green


def tg_exact(x, y, t, A, nu, L):
    k = 2 * math.pi / L
    E = math.exp(-nu * 2 * k * k * t)
    return A * np.sin(k * x) * np.cos(k * y) * E, -A * np.cos(k * x) * np.sin(k * y) * E


def case_taylor_green(R, smoke):
    """2-D vortex in the x-y plane of [0,1)^2 x a thin periodic slab (n x n x 8 nodes)."""
    A, nu, L, T = 1.0, 0.01, 1.0, 0.2 if smoke else 0.5
    rng = np.random.default_rng(9)
    probes = rng.uniform(0.05, 0.95, size=(4 if smoke else 16, 2))
    rows = []

    def one(n, dt, kernel, convection=True, tag=""):
        nz = 8
        steps = round(T / dt)
        scene = {
            "description": "Taylor-Green vortex, bench/cases.py",
            "fluid": {"density": 1.0, "viscosity": nu, "box": [L, L, L * nz / n], "grid": [n, n, nz],
                      "convection": convection},
            "time": {"dt": T / steps, "end": T, "output_every": T},
            "kernel": kernel,
            "initial_velocity": {"type": "taylor-green", "amplitude": A},
            "snapshots": {"every": T, "fields": ["velocity"]},
            "probes": [{"name": f"q{i}", "type": "velocity", "at": [p[0], p[1], 0.37 * L * nz / n]}
                       for i, p in enumerate(probes)],
        }
        res, run, wall, rss = R.ibsolve(scene, f"tg_n{n}_dt{steps}_{kernel}{tag}")
        snap = sorted((res / "snapshots").glob("fluid_*.vti"))[-1]
        u = read_vti_velocity(snap)
        h = L / n
        x, y = np.meshgrid(np.arange(n) * h, np.arange(n) * h, indexing="xy")  # [j, i]
        ue, ve = tg_exact(x, y, T, A, nu, L)
        err = math.sqrt(np.sum((u[:, :, :, 0] - ue) ** 2 + (u[:, :, :, 1] - ve) ** 2 + u[:, :, :, 2] ** 2)
                        / (nz * np.sum(ue ** 2 + ve ** 2)))
        pr = read_probes(res)
        num = den = 0.0
        for i, p in enumerate(probes):
            pu, pv = tg_exact(p[0], p[1], T, A, nu, L)
            num += (pr[f"q{i}_u"][-1] - pu) ** 2 + (pr[f"q{i}_v"][-1] - pv) ** 2 + pr[f"q{i}_w"][-1] ** 2
            den += pu ** 2 + pv ** 2
        rows.append(dict(n=n, dt=T / steps, steps=steps, kernel=kernel, convection=convection, wall=wall,
                         rss=rss, cells=n * n * nz, points=0, err=err, probe_err=math.sqrt(num / den),
                         loop=run["timings"]["driver"]["loop"], tag=tag))
        return rows[-1]

    grids = [8, 16] if smoke else [16, 32, 64, 128]
    cfl = 0.5  # dt = cfl h / A: the "default" time step of this case (see the text)
    for n in grids:
        for kernel in (["ib4"] if smoke else KERNELS):
            one(n, cfl * (L / n) / A, kernel)
    if not smoke:
        for c in (1.0, 0.25, 0.1):
            one(32, c * (L / 32) / A, "ib4")
            one(64, c * (L / 64) / A, "ib4")
    meta = dict(A=A, nu=nu, L=L, T=T, probes=len(probes), cfl=cfl, default=dict(n=32, kernel="ib4", cfl=cfl))
    return rows, meta


# ------------------------------------------------------------------------------------------
# case 2: Laplace sphere


def sphere_network(R, h, smoke):
    """gmsh (sphere.geo, R = 8 mm) -> fibregen -> prestress.py (x 0.9), mesh size 0.8 h."""
    mesh_mm = round(0.8 * h * 1e3, 4)
    d = R.work / "sphere" / f"m{mesh_mm}"
    net = d / "sphere_prestressed.json"
    if net.exists():
        return net, mesh_mm
    d.mkdir(parents=True, exist_ok=True)
    msh = d / "sphere.msh"
    R.run(["gmsh", "-2", ROOT / "geometry/sphere.geo", "-setnumber", "radius", 8, "-setnumber", "mesh_size",
           mesh_mm, "-format", "msh41", "-o", msh], d / "gmsh.log")
    R.run([R.tools / "fibregen", msh, "--config", ROOT / "examples/sphere/fibregen_sphere.json", "--output",
           d / "sphere.json", "--grid-spacing", h, "--quiet"], d / "fibregen.log")
    R.run([sys.executable, ROOT / "examples/sphere/prestress.py", d / "sphere.json", net, "--factor", 0.9],
          d / "prestress.log")
    return net, mesh_mm


def spring_balance_jump(net, X):
    """sum_k F_k . n_k / (4 pi R^2): the jump that the spring forces at X balance (n inward)."""
    seg = np.array(net["segments"])
    i, j = seg[:, 0].astype(int), seg[:, 1].astype(int)
    d = X[j] - X[i]
    l = np.linalg.norm(d, axis=1)
    f = (seg[:, 2] * (l - seg[:, 3]) / l)[:, None] * d
    F = np.zeros_like(X)
    np.add.at(F, i, f)
    np.add.at(F, j, -f)
    c = X.mean(axis=0)
    r = X - c
    rad = np.linalg.norm(r, axis=1)
    n_in = -r / rad[:, None]
    Rm = rad.mean()
    return float(np.sum(F * n_in) / (4 * math.pi * Rm ** 2)), float(Rm)


def sphere_scene(netfile, n, dt, kernel, end, convection=True, probes=True, snapshots=False, output_every=None):
    scene = {
        "description": "Laplace sphere, bench/cases.py (examples/sphere/scene_sphere.json with another grid/kernel/dt)",
        "structures": [{"network": str(netfile), "translate": [0.02, 0.02, 0.02]}],
        "fluid": {"density": 1000, "viscosity": 0.01, "box": [0.04] * 3, "grid": [n] * 3, "convection": convection},
        "time": {"dt": dt, "end": end, "output_every": output_every or end},
        "kernel": kernel,
    }
    if probes:
        scene["probes"] = [{"name": "p_in", "type": "pressure", "at": [0.02, 0.02, 0.02]},
                           {"name": "p_out", "type": "pressure", "at": [0.0, 0.0, 0.0]}]
    if snapshots:
        scene["snapshots"] = {"every": scene["time"]["output_every"], "fields": ["velocity", "pressure"]}
    return scene


def case_sphere(R, smoke):
    end = 2e-3 if smoke else 1e-2
    rows = []
    nets = {}

    def one(n, dt, kernel, tag="", threads=None):
        h = 0.04 / n
        netfile, mesh_mm = sphere_network(R, h, smoke)
        if netfile not in nets:
            nets[netfile] = json.loads(netfile.read_text())
        steps = round(end / dt)
        res, run, wall, rss = R.ibsolve(sphere_scene(netfile, n, end / steps, kernel, end),
                                        f"sphere_n{n}_dt{steps}_{kernel}{tag}", threads=threads)
        pr = read_probes(res)
        jump = pr["p_in"][-1] - pr["p_out"][-1]
        ref, Rm = spring_balance_jump(nets[netfile], last_frame(res))
        rows.append(dict(n=n, h=h, mesh=mesh_mm, dt=end / steps, steps=steps, kernel=kernel, wall=wall, rss=rss,
                         cells=n ** 3, points=run["points"], jump=jump, ref=ref, R=Rm, err=abs(jump - ref) / ref,
                         signed=(jump - ref) / ref, loop=run["timings"]["driver"]["loop"],
                         sps=run["timings"]["seconds_per_step"], threads=threads or R.threads, tag=tag))
        return rows[-1]

    grids = [16, 24] if smoke else [16, 24, 32, 48]
    for n in grids:
        for kernel in (["ib4"] if smoke else KERNELS):
            one(n, 1e-4, kernel)
    if not smoke:
        for dt in (2.5e-5, 5e-5, 2e-4):
            one(32, dt, "ib4")
    # The pressure field itself, one step in, for each kernel at 32^3: the jump from block
    # means (inside: the 5^3 nodes around the centre; outside: the 5^3 around the corner) and
    # the odd-even (checkerboard) amplitude inside, half the difference between the means of
    # the nodes with i + j + k even and odd.
    field = []
    if not smoke:
        netfile, _ = sphere_network(R, 0.04 / 32, smoke)
        for kernel in KERNELS:
            sc = sphere_scene(netfile, 32, 1e-4, kernel, 1e-4)
            sc["snapshots"] = {"every": 1e-4, "fields": ["pressure"]}
            res, run, wall, rss = R.ibsolve(sc, f"sphere_field_{kernel}")
            p = read_vti(sorted((res / "snapshots").glob("fluid_*.vti"))[-1], "pressure")
            pr = read_probes(res)
            ins = p[14:19, 14:19, 14:19]
            out = np.roll(p, 2, axis=(0, 1, 2))[:5, :5, :5]
            par = np.add.outer(np.add.outer(np.arange(5), np.arange(5)), np.arange(5)) % 2
            ref, _ = spring_balance_jump(nets.get(netfile) or json.loads(netfile.read_text()), last_frame(res))
            field.append(dict(kernel=kernel, probe=pr["p_in"][-1] - pr["p_out"][-1], block=ins.mean() - out.mean(),
                              odd_even=abs(ins[par == 0].mean() - ins[par == 1].mean()) / 2, ref=ref))
    meta = dict(end=end, default=dict(n=32, kernel="ib4", dt=1e-4), field=field)
    return rows, meta, one


# ------------------------------------------------------------------------------------------
# case 3: clamped circular membrane at 16 kPa


E_M, H_M, P_M, A_M = 5.4e6, 1e-4, 16e3, 5e-3


def membrane_ode(a=A_M, Eh=E_M * H_M, p=P_M, steps=20000):
    """Centre deflection of the clamped circle of radial/hoop linear fibres under a follower
    pressure: tests/libib/statics/membrane_reference.cpp, the same shooting, in numpy."""

    def rhs(Rr, y):
        r, z, H = y
        V = -p * r * r / 2
        RT = math.hypot(H, V)
        lam = 1.0 + RT / (Rr * Eh)
        dz = lam * V / RT
        return np.array([lam * H / RT, dz, Eh * (r / Rr - 1.0) + p * r * dz])

    def shoot(l0):
        eps = 1e-7 * a
        T0 = Eh * (l0 - 1.0)
        s = -p * l0 * eps / (2 * T0)
        y = np.array([l0 * eps, 0.5 * eps * l0 * s, eps * T0 * math.sqrt(1 - s * s)])
        hstep = (a - eps) / steps
        Rr = eps
        for _ in range(steps):
            k1 = rhs(Rr, y)
            k2 = rhs(Rr + hstep / 2, y + hstep / 2 * k1)
            k3 = rhs(Rr + hstep / 2, y + hstep / 2 * k2)
            k4 = rhs(Rr + hstep, y + hstep * k3)
            y = y + hstep / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            Rr += hstep
        return y

    lo, hi = 1.0 + 1e-14, 3.0
    for _ in range(60):  # 2^-60 of the bracket: far below the error measured
        mid = 0.5 * (lo + hi)
        if shoot(mid)[0] < a:
            lo = mid
        else:
            hi = mid
    return -shoot(0.5 * (lo + hi))[1]


def polar_net(nr, tether, a=A_M):
    """The tests' clamped polar disc (tests/libib/forces/quad_net.cpp: polar_disc,
    build_quad_net, clamp_boundary) as a network file: nr rings x 4 nr sectors, Eq. 6 points,
    s = 2 E h A_E / l^2, rest length l/2, boundary midpoints tethered at tether_factor x s_max.
    Returns (network dict, index of the centre point)."""
    nt = 4 * nr
    nodes = [(0.0, 0.0, 0.0)]
    for ring in range(1, nr + 1):
        for k in range(nt):
            r, th = a * ring / nr, 2 * math.pi * k / nt
            nodes.append((r * math.cos(th), r * math.sin(th), 0.0))
    nodes = np.array(nodes)

    def nid(ring, k):
        return 1 + (ring - 1) * nt + (k % nt)

    quads = []
    for ring in range(1, nr + 1):
        for k in range(nt):
            n1 = 0 if ring == 1 else nid(ring - 1, k + 1)
            n2 = 0 if ring == 1 else nid(ring - 1, k)
            quads.append((n1, n2, nid(ring, k), nid(ring, k + 1)))
    pts, edge_point, edge_uses = [], {}, {}

    def mid(n1, n2):
        key = (min(n1, n2), max(n1, n2))
        edge_uses[key] = edge_uses.get(key, 0) + 1
        if key not in edge_point:
            edge_point[key] = len(pts)
            pts.append((nodes[n1] + nodes[n2]) / 2)
        return edge_point[key]

    elements = []
    for Q in quads:
        N = [nodes[q] for q in Q]
        p = [mid(Q[0], Q[1]), mid(Q[2], Q[3]), mid(Q[0], Q[3]), mid(Q[1], Q[2]), len(pts)]
        c = (N[0] + N[1] + N[2] + N[3]) / 4
        pts.append(c)
        area = float(np.linalg.norm(np.cross(N[2] - N[0], N[3] - N[1])) / 2)
        e1, e2 = pts[p[0]] - c, pts[p[2]] - c
        recon = np.linalg.solve(np.column_stack([e1, e2, np.cross(e1, e2)]), N[0] - c)
        elements.append({"region": 0, "points": p, "area": area, "recon": [float(v) for v in recon]})
    P = np.array(pts)
    segments = []
    for el in elements:
        p = el["points"]
        for e1, e2 in ((p[0], p[1]), (p[2], p[3])):
            l1, l2 = np.linalg.norm(P[e1] - P[p[4]]), np.linalg.norm(P[e2] - P[p[4]])
            s = 2 * E_M * H_M * el["area"] / (l1 + l2) ** 2
            segments.append([e1, p[4], s, float(l1)])
            segments.append([p[4], e2, s, float(l2)])
    smax = max(s[2] for s in segments)
    k_t = tether[1] * smax if tether[0] == "factor" else tether[1]
    tethers = [[pt, *map(float, P[pt]), k_t] for key, pt in edge_point.items()
               if edge_uses[key] == 1]
    net = {"format": "fibre-network", "version": 1, "units": "SI",
           "source": {"mesh": f"polar disc a = 5 mm, {nr} x {nt} (bench/cases.py)", "sha256": "", "generator": "bench/cases.py"},
           "materials": [{"name": "membrane", "E": E_M, "thickness": H_M}],
           "regions": [{"name": "membrane", "material": 0}],
           "points": [[float(v) for v in x] for x in P], "segments": segments, "elements": elements,
           "chords": [], "tethers": tethers}
    return net, edge_point[(0, 0)]


K_CLAMP_IB = 10800.0  # N/m: 10 x the square net's 1080 N/m segments, the clamp of test_static_ib.cpp


def tether_label(t):
    return f"{t[1]:g} × s_max" if t[0] == "factor" else f"{t[1]:g} N/m"


def case_membrane(R, smoke):
    w_ref = membrane_ode(steps=4000 if smoke else 20000)
    rows = []

    def net_file(nr, tether):
        f = R.work / "membrane" / f"polar_nr{nr}_{tether[0]}{tether[1]:g}.json"
        if not f.exists():
            f.parent.mkdir(parents=True, exist_ok=True)
            net, centre = polar_net(nr, tether)
            f.write_text(json.dumps(net))
            (f.with_suffix(".centre")).write_text(str(centre))
        return f, int(f.with_suffix(".centre").read_text())

    def static(nr, tether=("factor", 1e4)):
        f, centre = net_file(nr, tether)
        scene = {"description": "clamped polar membrane, 16 kPa, mode static (bench/cases.py)", "mode": "static",
                 "structures": [{"network": str(f)}],
                 "loads": [{"type": "pressure", "region": "membrane", "value": P_M, "ramp": 1.0}]}
        res, run, wall, rss = R.ibsolve(scene, f"membrane_static_nr{nr}_{tether[0]}{tether[1]:g}")
        X = last_frame(res)
        w = X[centre, 2]
        rows.append(dict(mode="static", nr=nr, n=None, kernel="", dt=None, safety=None, tether=tether, wall=wall,
                         rss=rss, points=run["points"], cells=0, w=w, err=abs(w - w_ref) / w_ref,
                         signed=(w - w_ref) / w_ref, iterations=run["static"]["iterations"],
                         converged=run["static"]["converged"], spacing=A_M / nr / 2))
        return rows[-1]

    def static_ib(n, kernel="ib4", safety=0.5):
        nr = n // 4  # fibre points 0.5 h apart (radially), net refined with the grid
        tether = ("stiffness", K_CLAMP_IB)
        f, centre = net_file(nr, tether)
        scene = {"description": "clamped polar membrane, 16 kPa, mode static-ib (bench/cases.py; the settings of "
                                "tests/libib/run/test_static_ib.cpp, dt auto)",
                 "mode": "static-ib",
                 "structures": [{"network": str(f), "translate": [0.01, 0.01, 0.01]}],
                 "fluid": {"density": 1000.0, "viscosity": 10.0, "box": [0.02] * 3, "grid": [n] * 3, "convection": False},
                 "time": {"dt": "auto", "dt_safety": safety, "end": 0.1, "output_every": 0.001},
                 "kernel": kernel,
                 "loads": [{"type": "pressure", "region": "membrane", "value": P_M, "ramp": 0.005}],
                 "static_ib": {"velocity_tolerance": 0.01, "displacement_tolerance": 1e-6}}
        res, run, wall, rss = R.ibsolve(scene, f"membrane_staticib_n{n}_{kernel}_s{safety:g}", allow_fail=True)
        X = last_frame(res)
        w = X[centre, 2] - 0.01
        si = run.get("static_ib", {})
        rows.append(dict(mode="static-ib", nr=nr, n=n, kernel=kernel, dt=run["time_step"]["dt"], safety=safety,
                         tether=tether, wall=wall, rss=rss, points=run["points"], cells=n ** 3, w=w,
                         err=abs(w - w_ref) / w_ref, signed=(w - w_ref) / w_ref, iterations=run.get("steps"),
                         converged=si.get("converged", False), t_rest=si.get("time"), spacing=A_M / nr / 2))
        return rows[-1]

    for nr in ([4, 8] if smoke else [4, 8, 16, 32]):
        static(nr)
    if not smoke:
        for nr in (4, 8):  # the static-ib nets (their clamp) in mode static: the same network both ways
            static(nr, ("stiffness", K_CLAMP_IB))
        for n in (16, 24, 32, 48):
            static_ib(n)
        for kernel in ("ib6", "bspline4", "ib3"):
            static_ib(16, kernel)
            static_ib(32, kernel)
        for safety in (0.25, 0.9):
            static_ib(16, safety=safety)
            static_ib(32, safety=safety)
    else:
        static_ib(16)
    meta = dict(w_ref=w_ref)
    return rows, meta


# ------------------------------------------------------------------------------------------
# extras


def extras(R, sphere_one, tg_rows, sphere_rows):
    out = {}
    # threads 1 vs 2: the sphere at 48^3, and at 32^3
    thr = []
    for n in (32, 48, 64):
        base = next((r for r in sphere_rows if r["n"] == n and r["kernel"] == "ib4" and r["dt"] == 1e-4 and not r["tag"]), None)
        if base is None:
            base = sphere_one(n, 1e-4, "ib4", tag="_t1")
            sphere_rows.remove(base)
        two = sphere_one(n, 1e-4, "ib4", tag="_t2", threads=2)
        sphere_rows.remove(two)
        thr.append((n, base, two))
    out["threads"] = thr
    # skipping, each on and off, on the sphere at 48^3 (400 steps, an output every 4 ms so
    # that what happens at output times shows)
    netfile, _ = sphere_network(R, 0.04 / 48, False)
    skip = []
    for label, kw in (("convection on, 2 pressure probes, no snapshots (as the case)", {}),
                      ("convection off (Stokes)", {"convection": False}),
                      ("no pressure probes (no pressure solve at outputs)", {"probes": False}),
                      ("snapshots at every output (velocity + pressure, 11 files)", {"snapshots": True})):
        res, run, wall, rss = R.ibsolve(sphere_scene(netfile, 48, 1e-4, "ib4", 4e-2, output_every=4e-3, **kw),
                                        f"skip_{len(skip)}", repeats=2)
        drv = run["timings"]["driver"]
        skip.append((label, wall, max(R.last_walls), drv["loop"], drv["output"]))
    out["skip"] = skip
    # memory: peak RSS of 2-step runs, fluid only on growing grids (per cell), and the sphere
    # with finer and finer nets on one grid (per point)
    mem_cells = []
    for n in (32, 64, 96, 128):
        scene = {"fluid": {"grid": [n] * 3, "box": [0.04] * 3}, "time": {"dt": 1e-4, "end": 2e-4},
                 "initial_velocity": {"type": "taylor-green", "amplitude": 0.01}}
        res, run, wall, rss = R.ibsolve(scene, f"mem_fluid_{n}")
        mem_cells.append((n ** 3, rss))
    mem_pts = []
    for mesh_mm in (1.0, 0.5, 0.35, 0.25):
        netfile, _ = sphere_network(R, mesh_mm / 0.8 * 1e-3, False)
        res, run, wall, rss = R.ibsolve(sphere_scene(netfile, 32, 1e-5, "ib4", 2e-5), f"mem_sphere_{mesh_mm}")
        mem_pts.append((run["points"], rss))
    out["mem_cells"], out["mem_pts"] = mem_cells, mem_pts
    return out


# ------------------------------------------------------------------------------------------
# fibregen and ibpost stages, each on and off (issue 9: "fibregen and ibpost doing only the
# stages their options need")

STAGES_HEADING = "## fibregen and ibpost stages, each on and off"
FIBREGEN_STAGE_RE = {
    "read": r"read in ([0-9.]+) s",
    "checks": r"mesh checks ([0-9.]+) s",
    "build": r"network built in ([0-9.]+) s",
    "hash": r"mesh hashed in ([0-9.]+) s",
    "validate": r"validated in ([0-9.]+) s",
    "write": r"wrote .* in ([0-9.]+) s",
}


def median_run(R, cmd, log, repeats, before=None):
    """Runs cmd `repeats` times; returns (median wall, peak RSS over the runs, all walls).
    before(): called ahead of each run, untimed (removes the previous run's output)."""
    return interleaved(R, {0: (cmd, log, before)}, repeats)[0]


def interleaved(R, jobs, repeats, first=None):
    """jobs: key -> (cmd, log, before or None). Runs them in turn, `repeats` rounds (a load
    spike of the shared machine then hits one run of several variants, not all runs of one);
    returns key -> (median wall, peak RSS over the runs, all walls). first: key -> (wall, rss)
    of a round run already (it counts as one of the `repeats`)."""
    walls = {k: [first[k][0]] if first else [] for k in jobs}
    rss = {k: first[k][1] if first else 0.0 for k in jobs}
    repeats -= 1 if first else 0
    for _ in range(repeats):
        for k, (cmd, log, before) in jobs.items():
            if before:
                before()
            w, r = R.run(cmd, log)
            walls[k].append(w)
            rss[k] = max(rss[k], r)
    return {k: (float(np.median(walls[k])), rss[k], walls[k]) for k in jobs}


def stages(R, smoke):
    """fibregen on the mitral valve's static mesh (examples/mitral) with each optional stage on
    and off, and ibpost on a short mitral run with several frames, with each output on and off.
    The .geo meshing (gmsh) is done once, outside the timings. Median of `reps` runs each."""
    import re
    reps = 1 if smoke else 5
    d = R.work / "stages"
    d.mkdir(parents=True, exist_ok=True)
    fg_exe, post_exe = R.tools / "fibregen", R.tools / "ibpost"
    if not post_exe.is_file():
        raise Failure(f"cases.py: {post_exe} not found (build it, or pass --tools DIR)")
    config = ROOT / "examples/mitral/fibregen_valve.json"
    h = 0.044 / 64  # the grid spacing of examples/mitral/scene_quick.json
    out = {"reps": reps, "load_start": os.getloadavg(), "fibregen": [], "ibpost": []}
    out["startup"] = float("nan") if smoke else median_run(R, [fg_exe, "--version"], d / "version.log", reps)[0]
    # The example's mesh (0.5 mm), and a finer one where the stages outweigh the start-up.
    for mesh_mm in ([2.0] if smoke else [0.5, 0.15]):
        msh = d / f"mitral_{mesh_mm}.msh"
        R.run(["gmsh", "-2", ROOT / "geometry/mitral_valve.geo", "-setnumber", "mesh_size", mesh_mm,
               "-setnumber", "gap", 1.5, "-format", "msh41", "-o", msh], d / f"gmsh_{mesh_mm}.log")
        net = d / f"valve_{mesh_mm}.json"
        base = [fg_exe, msh, "--config", config, "--output", net]
        # (stage, option that turns it on, the run with it on, the run with it off)
        variants = [("summary printed (info log)", "(no --quiet)", [], ["--quiet"]),
                    ("gap check", "--grid-spacing H", ["--quiet", "--grid-spacing", h], ["--quiet"]),
                    ("ParaView file", "--vtk FILE.vtp", ["--quiet", "--vtk", d / "valve.vtp"], ["--quiet"]),
                    ("IBAMR files", "--ibamr PREFIX", ["--quiet", "--ibamr", d / "valve_ibamr"], ["--quiet"]),
                    ("network as JSON, not CBOR", "--output .json (off: .cbor)", ["--quiet"], "cbor")]
        if smoke:  # one run with every optional stage on, one with none
            variants = [("every optional stage", "all options", ["--grid-spacing", h, "--vtk", d / "valve.vtp",
                                                                  "--ibamr", d / "valve_ibamr"], ["--quiet"])]
        jobs, files, first = {}, {}, {}
        for extra in [v[2] for v in variants] + [v[3] for v in variants]:
            key = tuple(map(str, extra))
            if key in jobs:
                continue
            cmd = base + list(extra) if extra != "cbor" else base[:-1] + [d / f"valve_{mesh_mm}.cbor", "--quiet"]
            log = d / f"fibregen_{mesh_mm}_{len(jobs)}.log"
            jobs[key] = (cmd, log, lambda: [f.unlink(missing_ok=True) for f in (d / "valve.vtp", d / "valve_ibamr.vertex")])
            # What a run with these options writes (once, before the timings).
            jobs[key][2]()
            first[key] = R.run(cmd, log)
            files[key] = {"vtp": (d / "valve.vtp").exists(), "ibamr": (d / "valve_ibamr.vertex").exists(),
                          "log": log.read_text()}
        timed = interleaved(R, jobs, reps, first)
        rows = []
        for stage, option, on, off in variants:
            a, b = (tuple(map(str, x)) for x in (on, off))
            rows.append(dict(stage=stage, option=option, on=timed[a][0], off=timed[b][0], rss_on=timed[a][1],
                             rss_off=timed[b][1], walls_on=timed[a][2], walls_off=timed[b][2], files_on=files[a],
                             files_off=files[b]))
        # The stages that always run, as fibregen times them itself (the run with its info log).
        log = files[tuple(map(str, variants[0][2]))]["log"]
        inside = {k: float(m.group(1)) for k, rx in FIBREGEN_STAGE_RE.items() if (m := re.search(rx, log))}
        quads = re.search(r"([0-9]+) quads", log)
        out["fibregen"].append(dict(mesh=mesh_mm, quads=int(quads.group(1)) if quads else 0, rows=rows,
                                    inside=inside))
    # ibpost: the example's quick scene, shortened (300 steps, a frame every 50: 7 frames; one
    # velocity snapshot at the end for the fluid picture), on the 0.5 mm network just built.
    scene = json.loads((ROOT / "examples/mitral/scene_quick.json").read_text())
    net = d / ("valve_2.0.json" if smoke else "valve_0.5.json")
    steps, every = (20, 5) if smoke else (300, 50)
    dt = scene["time"]["dt"]
    scene["structures"][0]["network"] = str(net)
    scene["time"].update(end=steps * dt, output_every=every * dt)
    scene["snapshots"] = {"every": steps * dt, "fields": ["velocity"]}
    if smoke:
        scene["fluid"]["grid"] = [16] * 3
    res, run, wall, rss = R.ibsolve(scene, "stages_mitral", repeats=0)
    post = d / "post"
    clear = lambda: shutil.rmtree(post, ignore_errors=True)  # noqa: E731
    # The pictures (four Python processes) dwarf the rest: the --no-X runs are timed twice,
    # with the pictures on (as asked) and with them off.
    variants = [("all outputs", "--frames all", []),
                ("no .vtp series", "--no-vtk", ["--no-vtk"]),
                ("no elements.csv", "--no-csv", ["--no-csv"]),
                ("no summary.json", "--no-summary", ["--no-summary"]),
                ("no pictures", "--no-plots", ["--no-plots"]),
                ("last frame only", "--frames last", ["--frames", "last"]),
                ("elements.csv only", "--no-vtk --no-summary --no-plots", ["--no-vtk", "--no-summary", "--no-plots"])]
    for plots in ([False] if smoke else [True, False]):
        jobs, info, first = {}, {}, {}
        for label, option, extra in variants:
            if (plots and label == "elements.csv only") or (not plots and label == "no pictures"):
                continue
            args = ["--frames", "all"] + extra if "--frames" not in extra else list(extra)
            if not plots and "--no-plots" not in args:
                args.append("--no-plots")
            log = d / f"ibpost_{'p' if plots else 'np'}_{len(jobs)}.log"
            cmd = [post_exe, net, res, "-o", post] + args
            jobs[label] = (cmd, log, clear)
            clear()
            first[label] = R.run(cmd, log)  # the first round; what it writes and computes
            comp = re.search(r"([0-9]+) frame\(s\) chosen, ([0-9]+) computed", log.read_text())
            files = sorted(str(p.relative_to(post)) for p in post.rglob("*") if p.is_file()) if post.exists() else []
            info[label] = dict(label=label, option=option, plots=plots, files=files,
                               chosen=int(comp.group(1)) if comp else -1, computed=int(comp.group(2)) if comp else -1)
        for label, (m, r, walls) in interleaved(R, jobs, reps, first).items():
            out["ibpost"].append(dict(info[label], wall=m, rss=r, walls=walls))
    out["frames"] = len(list((res / "frames").glob("frame_*.bin")))
    out["post_mesh"], out["steps"], out["every"] = net.stem.split("_")[1], steps, every
    out["points"] = run["points"]
    out["load_end"] = os.getloadavg()
    return out


def check_stages(st):
    """What the smoke run can check: a stage turned off leaves no output behind."""
    msgs = []
    for fg in st["fibregen"]:
        for r in (r for r in fg["rows"] if r["option"] == "all options"):
            if not (r["files_on"]["vtp"] and r["files_on"]["ibamr"]) or r["files_off"]["vtp"] or r["files_off"]["ibamr"]:
                msgs.append(f"fibregen stages: --vtk/--ibamr files do not follow the options ({r['stage']})")
    by = {r["option"]: r for r in st["ibpost"]}
    want = {"--frames all": ("surface.pvd", "elements.csv", "summary.json"), "--no-vtk": ("elements.csv", "summary.json"),
            "--no-csv": ("surface.pvd", "summary.json"), "--no-summary": ("surface.pvd", "elements.csv")}
    for opt, files in want.items():
        got = [f for f in ("surface.pvd", "elements.csv", "summary.json") if f in by[opt]["files"]]
        if tuple(got) != files:
            msgs.append(f"ibpost {opt}: wrote {got}, expected {list(files)}")
    csv = by["--no-vtk --no-summary --no-plots"]
    print(f"check: ibpost elements.csv only: {csv['chosen']} frames chosen, {csv['computed']} computed")
    if csv["computed"] != 1 or csv["chosen"] < 2:
        msgs.append("ibpost: elements.csv alone should compute the last frame only")
    return msgs


def stages_lines(st):
    """The report's section (also spliced alone into an existing report by --only stages)."""
    L = []
    w = L.append
    w(STAGES_HEADING + "\n")
    la, lb = st["load_start"], st["load_end"]
    w(f"Measured {st.get('date', '?')} (commit {st.get('commit', '?')}), load average (1, 5, 15 min) "
      f"{la[0]:.2f}, {la[1]:.2f}, {la[2]:.2f} at the start and {lb[0]:.2f}, {lb[1]:.2f}, {lb[2]:.2f} at the end "
      "(other simulations share the 2 cores: compare the figures of one table with each other, not with other "
      f"sections). Wall clock of the whole process, the **median of {st['reps']} runs** (the variants of a table "
      "run in turn, round after round, so that a load spike hits one run of several), peak RSS (max over the runs) "
      "from `/usr/bin/time`; gmsh's meshing of the .geo is done once beforehand and is not in the figures. "
      f"`fibregen --version` alone takes **{st['startup']:.2f} s** (the start-up: mostly the dynamic loader "
      "resolving the ~110 shared libraries that gmsh, OpenCASCADE, assimp and VTK bring). Made by "
      f"`{st.get('command', 'bench/cases.py')}`.\n")
    for fg in st["fibregen"]:
        w(f"**fibregen**, `examples/mitral/fibregen_valve.json` on `geometry/mitral_valve.geo` meshed at "
          f"mesh_size {fg['mesh']} mm ({fg['quads']} quads); \"off\" is the run without the option (`--quiet`, "
          "JSON output, no other option):\n")
        w("| stage | option | on [s] | off [s] | saved [s] | saved | runs on; off, min–max [s] | peak RSS on / off [MiB] |")
        w("| --- | --- | --- | --- | --- | --- | --- | --- |")
        for r in fg["rows"]:
            saved = r["on"] - r["off"]
            w(f"| {r['stage']} | `{r['option']}` | {r['on']:.3f} | {r['off']:.3f} | {saved:+.3f} | "
              f"{saved / r['on'] * 100:+.0f} % | {min(r['walls_on']):.2f}–{max(r['walls_on']):.2f}; "
              f"{min(r['walls_off']):.2f}–{max(r['walls_off']):.2f} | {r['rss_on']:.0f} / {r['rss_off']:.0f} |")
        if fg["inside"]:
            w("\nThe stages that always run, as fibregen times them itself (its info log): " +
              ", ".join(f"{k} {v:.2f} s" for k, v in fg["inside"].items()) + ".\n")
    w(f"**ibpost** on a short mitral run (`examples/mitral/scene_quick.json` cut to "
      f"{st['steps']} steps, a frame every {st['every']}: {st['frames']} frames, {st['points']} points, one velocity "
      f"snapshot at the end), network of the {st['post_mesh']} mm mesh; \"all outputs\" is `--frames all` with the "
      ".vtp series, elements.csv, summary.json and the pictures; each other row turns one thing off (\"saved\" "
      "against \"all outputs\" of the same table):\n")
    for plots in (True, False):
        rows = [r for r in st["ibpost"] if r["plots"] == plots]
        if not rows:
            continue
        if not plots and any(r["plots"] for r in st["ibpost"]):
            w("\nThe same without the pictures (`--no-plots` in every run), where the other stages show:\n")
        base = rows[0]["wall"]
        w("| outputs | options | wall [s] | saved [s] | saved | runs, min–max [s] | frames chosen / computed | "
          "peak RSS [MiB] | files |")
        w("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
        for r in rows:
            opt = r["option"] + ("" if plots or "--no-plots" in r["option"] else " --no-plots")
            w(f"| {r['label']} | `{opt}` | {r['wall']:.3f} | {base - r['wall']:+.3f} | "
              f"{(base - r['wall']) / base * 100:+.0f} % | {min(r['walls']):.2f}–{max(r['walls']):.2f} | "
              f"{r['chosen']} / {r['computed']} | {r['rss']:.0f} | {len(r['files'])} |")
    w("\nA saving smaller than the min–max spread of the runs is noise of the shared machine, not a cost of the "
      "stage. The pictures are one Python process (`ibplot.py batch`); its start-up with the matplotlib imports "
      "is most of their time. \"frames chosen / computed\": from ibpost's log; without the .vtp series and "
      "summary.json only the last chosen frame is read and computed.")
    w("")
    return L


# ------------------------------------------------------------------------------------------
# report


def pareto(rows, key="err"):
    """Indices of rows on the front: no other row is both faster and more accurate."""
    front = []
    for i, r in enumerate(rows):
        if not (math.isfinite(r["wall"]) and math.isfinite(r[key])):
            continue
        dominated = any(o is not r and o["wall"] <= r["wall"] and o[key] <= r[key] and
                        (o["wall"] < r["wall"] or o[key] < r[key]) for o in rows
                        if math.isfinite(o["wall"]) and math.isfinite(o[key]))
        if not dominated:
            front.append(i)
    return front


def plot_front(ax, rows, key, is_default, group, label_of, title, note=None):
    """One line per group (sorted by wall time), the Pareto front, the default starred;
    note(r): a short text next to each point (the grid)."""
    groups = {}
    for r in rows:
        groups.setdefault(group(r), []).append(r)
    markers = "osD^v<>ph*"
    for gi, (g, rs) in enumerate(sorted(groups.items(), key=lambda kv: str(kv[0]))):
        rs = [r for r in sorted(rs, key=lambda r: r["wall"]) if math.isfinite(r["wall"])]
        ax.plot([r["wall"] for r in rs], [r[key] for r in rs], marker=markers[gi % len(markers)], color=f"C{gi % 10}",
                label=label_of(g), lw=1, ms=5)
        if note:
            for r in rs:
                ax.annotate(note(r), (r["wall"], r[key]), textcoords="offset points", xytext=(4, 3), fontsize=6,
                            color=f"C{gi % 10}")
    fr = sorted((rows[i] for i in pareto(rows, key)), key=lambda r: r["wall"])
    ax.step([r["wall"] for r in fr], [r[key] for r in fr], where="post", color="k", lw=0.8, ls=":",
            label="Pareto front")
    labelled = False
    for r in rows:
        if is_default(r):
            ax.plot([r["wall"]], [r[key]], marker="*", ms=16, mfc="none", mec="k", mew=1.5, ls="none",
                    label=None if labelled else "default")
            labelled = True
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time of the ibsolve run [s]")
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)


def on_front(rows, key, is_default):
    fr = pareto(rows, key)
    d = [i for i, r in enumerate(rows) if is_default(r)]
    return bool(d) and d[0] in fr, [rows[i] for i in fr]


def fmt_g(x, d=3):
    return "–" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:.{d}g}"


def write_report(args, machine, results, md_path, fig_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig_dir.mkdir(parents=True, exist_ok=True)
    rel = os.path.relpath(fig_dir, md_path.parent)
    L = []
    w = L.append
    w("# Whole-case benchmarks: run time against error (issue 9)\n")
    w("**Generated by `bench/cases.py`; do not edit by hand** (rerun the script). Every row is one "
      "`ibsolve` process through the real tools (gmsh + `fibregen` for the sphere), timed from outside "
      "(wall clock of the whole process: reading the network, setup, steps and output; the best of 3 runs for "
      "runs under 2 s, of 2 under 10 s, else one) with its peak "
      "resident memory from `/usr/bin/time`. FFTW plans (`--fft-planning measure`, the default) come from a wisdom "
      "file that the script fills once per grid before the timed runs. One thread unless stated.\n")
    w("| | |\n| --- | --- |")
    for k, v in machine.items():
        w(f"| {k} | {v} |")
    w("")
    tg, tgm = results["tg"]
    sph, sphm = results["sphere"]
    mem, memm = results["membrane"]

    # ---- Taylor-Green
    w("## 1. Taylor–Green vortex\n")
    w(f"Fluid only (no structure): the scene's `\"initial_velocity\": {{\"type\": \"taylor-green\", \"amplitude\": "
      f"{tgm['A']}}}` in the x–y plane of a box [0, {tgm['L']}) × [0, {tgm['L']}) × a slab of 8 nodes "
      f"(n × n × 8 grid, cubic cells), ρ = 1 kg/m³, μ = {tgm['nu']} Pa·s, convection on, run to "
      f"T = {tgm['T']} s. The exact solution is the initial field times exp(−ν (k_x² + k_y²) T) "
      "(`libib/fluid/taylor_green.hpp`; without a drift the convective term is a gradient that the "
      "projection removes, so this measures the viscous step and the projection). Two errors:\n")
    w("- **grid error**: relative L2 of the velocity at all nodes (from the snapshot `.vti` the run writes "
      "at T) against the exact field. The kernel plays no part in it (nothing is spread).")
    w(f"- **probe error**: relative L2 over {tgm['probes']} velocity probes at fixed random positions "
      "(`probes.csv`): the velocity interpolated with the scene's kernel, as fibre points see it. This is "
      "where the kernel matters.\n")
    w(f"dt = c h / A; the runs at c = {tgm['cfl']} are the grid/kernel series. There is no default dt for a "
      f"fluid-only scene (`\"dt\": \"auto\"` needs springs); the point marked as default is the scene "
      f"defaults (grid 32, `ib4`) at c = {tgm['cfl']}.\n")
    w("| n | kernel | dt [s] | steps | wall [s] | loop [s] | peak RSS [MiB] | grid error | probe error |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in sorted(tg, key=lambda r: (r["n"], KERNELS.index(r["kernel"]), -r["dt"])):
        w(f"| {r['n']} | {r['kernel']} | {r['dt']:.3g} | {r['steps']} | {r['wall']:.2f} | {r['loop']:.2f} | "
          f"{r['rss']:.0f} | {r['err']:.3e} | {r['probe_err']:.3e} |")
    w("")
    base = sorted([r for r in tg if r["kernel"] == "ib4" and abs(r["dt"] * r["n"] / tgm["L"] - tgm["cfl"]) < 1e-9],
                  key=lambda r: r["n"])
    if len(base) > 1:
        orders = [math.log(a["err"] / b["err"]) / math.log(b["n"] / a["n"]) for a, b in zip(base, base[1:])]
        porders = [math.log(a["probe_err"] / b["probe_err"]) / math.log(b["n"] / a["n"]) for a, b in zip(base, base[1:])]
        w("Observed orders under refinement (ib4, c = %g): grid error %s; probe error %s.\n"
          % (tgm["cfl"], ", ".join(f"{o:.2f}" for o in orders), ", ".join(f"{o:.2f}" for o in porders)))
    isdef_tg = lambda r: (r["n"] == 32 and r["kernel"] == "ib4" and abs(r["dt"] * r["n"] - tgm["cfl"]) < 1e-9)
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.2))
    plot_front(axs[0], [r for r in tg if r["kernel"] == "ib4"], "err", isdef_tg,
               lambda r: ("ib4", round(r["dt"] * r["n"] / tgm["L"], 3)), lambda g: f"ib4, dt = {g[1]} h/A",
               "Taylor–Green: grid error (all nodes)", note=lambda r: str(r["n"]))
    plot_front(axs[1], tg, "probe_err", isdef_tg,
               lambda r: (r["kernel"], round(r["dt"] * r["n"] / tgm["L"], 3)), lambda g: f"{g[0]}, dt = {g[1]} h/A",
               "Taylor–Green: interpolated velocity at probes", note=lambda r: str(r["n"]))
    axs[0].set_ylabel("relative L2 error")
    fig.tight_layout()
    fig.savefig(fig_dir / "cases_taylor_green.png", dpi=110)
    plt.close(fig)
    w(f"![Taylor–Green: error against wall time]({rel}/cases_taylor_green.png)\n")
    for key, what, rs in (("err", "grid error (ib4 runs only: the other kernels give the same grid error)",
                           [r for r in tg if r["kernel"] == "ib4"]), ("probe_err", "probe error", tg)):
        ok, fr = on_front(rs, key, isdef_tg)
        w(f"- {what}: the default (32, ib4, c = {tgm['cfl']}) is **{'on' if ok else 'not on'}** the Pareto front "
          f"of the {len(rs)} runs; front: " + ", ".join(f"{r['n']}/{r['kernel']}/{r['steps']} steps" for r in
                                                     sorted(fr, key=lambda r: r['wall'])) + ".")
    w("")

    # ---- sphere
    w("## 2. Laplace-law sphere\n")
    w("`examples/sphere`: gmsh `geometry/sphere.geo` (R = 8 mm, mesh size 0.8 h) → `fibregen` "
      "(`examples/sphere/fibregen_sphere.json`, E h = 0.1 N/m) → `examples/sphere/prestress.py --factor 0.9` → "
      "`ibsolve` with the example's fluid (ρ = 1000, μ = 0.01, 40 mm box, convection on) on another grid, kernel "
      f"and dt, run to t = {sphm['end']} s. Error: |Δp_IB − Δp_ref| / Δp_ref with Δp_IB = p_in − p_out (the "
      "example's probes, last row of `probes.csv`) and Δp_ref = Σ F_k·n_k / (4π R²), the jump that the "
      "membrane's own spring forces balance at the last frame (n_k inward, R the mean radius of the points), as "
      "`tests/libib/run/test_laplace_sphere.cpp` measures it (≈ 2T/R = 2.5 Pa). Default: the example scene's "
      "32³, `ib4`, dt = 1e-4 s.\n")
    w("| grid | mesh [mm] | points | kernel | dt [s] | steps | wall [s] | s/step | peak RSS [MiB] | Δp_IB [Pa] | Δp_ref [Pa] | rel. error |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in sorted(sph, key=lambda r: (r["n"], KERNELS.index(r["kernel"]), -r["dt"])):
        w(f"| {r['n']}³ | {r['mesh']} | {r['points']} | {r['kernel']} | {r['dt']:.3g} | {r['steps']} | {r['wall']:.2f} | "
          f"{r['sps'] * 1e3:.2f} ms | {r['rss']:.0f} | {r['jump']:.5f} | {r['ref']:.5f} | {r['signed']:+.3e} |")
    w("")
    isdef_s = lambda r: r["n"] == 32 and r["kernel"] == "ib4" and abs(r["dt"] - 1e-4) < 1e-12
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    plot_front(ax, sph, "err", isdef_s, lambda r: (r["kernel"], r["dt"]), lambda g: f"{g[0]}, dt = {g[1]:g} s",
               "Laplace sphere: |Δp_IB − Δp_ref| / Δp_ref", note=lambda r: f"{r['n']}³")
    ax.set_ylabel("relative error of the pressure jump")
    fig.tight_layout()
    fig.savefig(fig_dir / "cases_sphere.png", dpi=110)
    plt.close(fig)
    w(f"![Laplace sphere: error against wall time]({rel}/cases_sphere.png)\n")
    ok, fr = on_front(sph, "err", isdef_s)
    w(f"- The default (32³, ib4, dt = 1e-4) is **{'on' if ok else 'not on'}** the Pareto front of all {len(sph)} runs; "
      "front: " + ", ".join(f"{r['n']}³/{r['kernel']}/dt {r['dt']:g}" for r in sorted(fr, key=lambda r: r['wall'])) + ".")
    for k in KERNELS:
        s = sorted([r for r in sph if r["kernel"] == k and abs(r["dt"] - 1e-4) < 1e-12], key=lambda r: r["n"])
        if len(s) > 1:
            w(f"- {k}, dt = 1e-4: errors " + ", ".join(f"{r['signed']:+.2e}" for r in s) + " at " +
              ", ".join(f"{r['n']}³" for r in s) + ("" if all(a["err"] > b["err"] for a, b in zip(s, s[1:]))
                                                     else " (**not monotone under refinement**)") + ".")
    w("")

    if sphm["field"]:
        w("**The pressure field** (one step, 32³, from a pressure snapshot): Δp from the probes, from block means "
          "(5³ nodes around the centre minus 5³ around the box corner), and the odd-even amplitude inside the sphere "
          "(half the difference between the mean of the nodes with i + j + k even and odd):\n")
        w("| kernel | Δp probes [Pa] | Δp block means [Pa] | Δp_ref [Pa] | probe error | block error | odd-even amplitude inside [Pa] |")
        w("| --- | --- | --- | --- | --- | --- | --- |")
        for f in sphm["field"]:
            w(f"| {f['kernel']} | {f['probe']:.5f} | {f['block']:.5f} | {f['ref']:.5f} | {(f['probe'] - f['ref']) / f['ref']:+.2e} | "
              f"{(f['block'] - f['ref']) / f['ref']:+.2e} | {f['odd_even']:.3e} |")
        w("\nib4 and ib6 satisfy Peskin's even-odd condition (the kernel's weights over even and over odd nodes each "
          "sum to 1/2); ib3 and bspline4 do not. The likely reason for their larger, sign-changing errors (not "
          "isolated further here): on this collocated grid with central differences the part of the spread force in "
          "the grid's odd-even modes is invisible to the discrete divergence, so the pressure does not balance it; "
          "the table shows the checkerboard it leaves in the pressure (amplitude column) and the jump short of the "
          "balance even in block means.\n")

    # ---- membrane
    w("## 3. Clamped circular membrane at 16 kPa, modes `static` and `static-ib`\n")
    w(f"The tests' clamped disc (a = 5 mm, E = 5.4 MPa, h = 0.1 mm, 16 kPa follower pressure along +z): a polar "
      "net of nr rings × 4 nr sectors whose fibres are radial and hoop, built by this script exactly as "
      "`tests/libib/forces/quad_net.cpp` builds it (`polar_disc`, Eq. 6 points, s = 2EhA/l², boundary "
      "midpoints tethered) and written as a network file. `fibregen` is not in this loop: the polar net's "
      "innermost quads have a collapsed edge, which fibregen refuses as degenerate, and the O-grid of "
      "`examples/membrane` has no radial/hoop fibres near the centre, so it has no exact reference. "
      f"Reference: the axisymmetric large-deformation ODE of `tests/libib/statics/membrane_reference.cpp` "
      f"(re-implemented in the script; w_ref = {memm['w_ref'] * 1e3:.5f} mm at the centre). Error: |w − w_ref| / w_ref "
      "of the centre point's deflection in the last frame.\n")
    w("- `static`: structure only (Newton; `ramp` 1, the solver's default options), tethers 1e4 × the stiffest "
      "segment (the tests' clamp). No fluid, grid, kernel or dt: only the net is refined. Default: the solver's "
      "options (all of them); nr = 8 is the tests' default case.")
    w(f"- `static-ib`: the settings of `tests/libib/run/test_static_ib.cpp` (docs/validation.md): 20 mm box, μ = 10 "
      "Pa·s Stokes, 5 ms ramp, at rest when max |u| < 1e-2 m/s and no point moves 1e-6 m per 1 ms, the membrane "
      f"clamped by tethers of {K_CLAMP_IB:g} N/m (10 × the square net's segment stiffness, as that test: stiff enough "
      "to hold the edge, soft enough for an affordable explicit step); nr = n/4 so that the points stay 0.5 h "
      "apart radially; `\"dt\": \"auto\"` with `dt_safety` 0.5 (the default) unless stated. (The polar net's "
      "stiffest springs are the hoop springs of the innermost ring, s ≈ 4Eh/Δθ, which grow with nr: a fixed dt that "
      "is stable at 16³ blows up at 32³.) Default: the scene's defaults, 32³ (`fluid.grid`), `ib4`, `dt_safety` 0.5.")
    w("- The rows with a clamp of 10800 N/m in mode `static` are the `static-ib` nets at 16³ and 32³ solved without "
      "fluid: the difference to those rows is what the fluid (the kernel-smoothed force) changes, the difference "
      "to the 1e4 × rows what the softer clamp changes.\n")
    w("| mode | nr × nt | point spacing [mm] | grid | kernel | dt [s] (safety) | clamp | points | wall [s] | peak RSS [MiB] | iterations / steps | converged | w [mm] | rel. error |")
    w("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in mem:
        dts = "–" if r["dt"] is None else f"{r['dt']:.3g} ({r['safety']:g})"
        w(f"| {r['mode']} | {r['nr']} × {4 * r['nr']} | {r['spacing'] * 1e3:.3f} | {str(r['n']) + '³' if r['n'] else '–'} | "
          f"{r['kernel'] or '–'} | {dts} | {tether_label(r['tether'])} | {r['points']} | {fmt_g(r['wall'])} | {fmt_g(r['rss'])} | "
          f"{r['iterations']} | {'yes' if r['converged'] else '**no**'} | {r['w'] * 1e3:.5f} | {r['signed']:+.3e} |")
    w("")
    st = sorted([r for r in mem if r["mode"] == "static" and r["tether"][0] == "factor"], key=lambda r: r["nr"])
    ib = sorted([r for r in mem if r["mode"] == "static-ib" and r["kernel"] == "ib4" and r["safety"] == 0.5], key=lambda r: r["n"])
    for name, rs in (("`static`", st), ("`static-ib` (ib4, safety 0.5, grid and net together)", ib)):
        if len(rs) > 1:
            w(f"Observed orders of the {name} error in the net spacing: " +
              ", ".join(f"{math.log(a['err'] / b['err']) / math.log(b['nr'] / a['nr']):.2f}" for a, b in zip(rs, rs[1:])) +
              " (errors " + ", ".join(f"{r['signed']:+.2e}" for r in rs) + ")" +
              ("; the error changes sign, so the last orders say little" if len({r["signed"] > 0 for r in rs}) > 1 else "") +
              ".\n")
    isdef_m = lambda r: (r["mode"] == "static" and r["nr"] == 8 and r["tether"][0] == "factor") or \
        (r["mode"] == "static-ib" and r["n"] == 32 and r["kernel"] == "ib4" and r["safety"] == 0.5)
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.2))
    plot_front(axs[0], mem, "err", isdef_m,
               lambda r: (r["mode"] + (", " + r["kernel"] if r["kernel"] else "") +
                          (f", safety {r['safety']:g}" if r["safety"] else "") +
                          (", clamp 10800 N/m" if r["mode"] == "static" and r["tether"][0] != "factor" else ""),),
               lambda g: g[0], "clamped membrane, 16 kPa: |w − w_ref| / w_ref",
               note=lambda r: f"{r['n']}³" if r["n"] else f"nr {r['nr']}")
    axs[0].set_ylabel("relative error of the centre deflection")
    for name, rs, mk in (("static (clamp 1e4 × s_max)", st, "o"), ("static-ib (ib4, safety 0.5)", ib, "s")):
        axs[1].loglog([r["spacing"] * 1e3 for r in rs], [r["err"] for r in rs], marker=mk, label=name)
    axs[1].set_xlabel("fibre-point spacing a / (2 nr) [mm]")
    axs[1].set_ylabel("relative error")
    axs[1].set_title("error against mesh size", fontsize=10)
    axs[1].grid(True, which="both", alpha=0.3)
    axs[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(fig_dir / "cases_membrane.png", dpi=110)
    plt.close(fig)
    w(f"![clamped membrane: error against wall time and mesh size]({rel}/cases_membrane.png)\n")
    for mode in ("static", "static-ib"):
        rs = [r for r in mem if r["mode"] == mode]
        ok, fr = on_front(rs, "err", isdef_m)
        d = "nr = 8" if mode == "static" else "32³, ib4, dt_safety 0.5"
        w(f"- `{mode}`: the default ({d}) is **{'on' if ok else 'not on'}** the Pareto front of the {len(rs)} "
          f"`{mode}` runs; front: " + ", ".join(
              (f"nr {r['nr']}" if mode == "static" else f"{r['n']}³/{r['kernel']}/safety {r['safety']:g}") +
              (f" (clamp {tether_label(r['tether'])})" if mode == "static" else "")
              for r in sorted(fr, key=lambda r: r["wall"])) + ".")
    same = [next((r for r in mem if r["mode"] == "static" and r["nr"] == 8 and r["tether"][0] != "factor"), None),
            next((r for r in mem if r["mode"] == "static-ib" and r["n"] == 32 and r["kernel"] == "ib4"
                  and r["safety"] == 0.5), None)]
    if all(same):
        a, b = same
        w(f"- The same network (nr = 8, clamp 10800 N/m) both ways: `static` {a['wall']:.2f} s, error {a['signed']:+.2e}; "
          f"`static-ib` at 32³ {b['wall']:.2f} s, error {b['signed']:+.2e}. The two modes' answers differ by "
          f"{(b['w'] - a['w']) / a['w'] * 100:+.2f} % on this net.")
    w("")

    ex = results.get("extras")
    if ex:
        w("## Threads, memory, skipping\n")
        w("**Threads 1 vs 2** (the sphere, ib4, dt = 1e-4, wall of the whole run; the second core is shared "
          "with the team, so the 2-thread figure is an upper bound):\n")
        w("| grid | points | 1 thread [s] | 2 threads [s] | speed-up | s/step 1 / 2 threads |")
        w("| --- | --- | --- | --- | --- | --- |")
        for n, a, b in ex["threads"]:
            w(f"| {n}³ | {a['points']} | {a['wall']:.2f} | {b['wall']:.2f} | {a['wall'] / b['wall']:.2f} | "
              f"{a['sps'] * 1e3:.2f} / {b['sps'] * 1e3:.2f} ms |")
        w("")
        c = np.array([m[0] for m in ex["mem_cells"]], float)
        r = np.array([m[1] for m in ex["mem_cells"]], float)
        b_cell, a0 = np.polyfit(c, r, 1)
        pts = np.array([m[0] for m in ex["mem_pts"]], float)
        rp = np.array([m[1] for m in ex["mem_pts"]], float)
        b_pt, a1 = np.polyfit(pts, rp, 1)
        w("**Memory** (peak RSS of the whole `ibsolve` process, 2-step runs, from `/usr/bin/time`): fluid only "
          "(a Taylor–Green field, no structure) on " + ", ".join(f"{round(x ** (1 / 3))}³ ({y:.0f} MiB)" for x, y in ex["mem_cells"]) +
          f": a linear fit gives **{b_cell * 2 ** 20:.0f} B per grid cell** (+ {a0:.0f} MiB). The sphere on 32³ with "
          "finer and finer nets: " + ", ".join(f"{int(x)} points ({y:.0f} MiB)" for x, y in ex["mem_pts"]) +
          f": **{b_pt * 2 ** 20:.0f} B per fibre point** (+ {a1:.0f} MiB; the network as read, the force models, "
          "the kernel weights, the frame buffers). A 64×32×32 grid (the paper's) costs "
          f"{b_cell * 65536:.0f} MiB on top of the constant.\n")
        w("**Skipping, each on and off** (the sphere at 48³, ib4, dt = 1e-4, 400 steps, an output every 4 ms; 3 runs each; "
          "`loop` (the time loop, outputs included) and `output` from `run.json` `timings.driver` of the fastest run):\n")
        w("| scene | wall, best of 3 [s] | slowest of the 3 [s] | loop [s] | output [s] |")
        w("| --- | --- | --- | --- | --- |")
        for label, wall, wmax, loop, drv in ex["skip"]:
            w(f"| {label} | {wall:.2f} | {wmax:.2f} | {loop:.3f} | {drv:.3f} |")
        w("\nDifferences smaller than the spread between the best and the slowest run are noise of the shared "
          "machine (see the load average above), not a cost of the option.")
        w("")
        w("Mode `static` against mode `static-ib` on the same membrane (section 3) is the \"no fluid in static mode\" "
          "skip.\n")

    if results.get("static_mitral"):
        L.extend(case_static_mitral.lines(*results["static_mitral"], fig_dir, rel, plot_front, fmt_g))
    if results.get("dynamic_mitral"):
        L.extend(case_dynamic_mitral.lines(*results["dynamic_mitral"], fig_dir, rel, plot_front, fmt_g))

    if results.get("stages"):
        L.extend(stages_lines(results["stages"]))

    w("## How this file was made\n")
    w("```")
    w(machine["command"])
    w("```")
    w("Each run's scene is in the work folder as `runs/<name>/scene.json` and was run as "
      "`ibsolve runs/<name>/scene.json -o runs/<name>/results -q -t 1 --wisdom fftw-wisdom`.")
    w("")
    md_path.parent.mkdir(parents=True, exist_ok=True)
    md_path.write_text("\n".join(L))


def splice_section(md_path, heading, lines):
    """Replaces the section `heading` of an existing report (up to the next "## ") with lines,
    or puts it before "## How this file was made"; a missing report gets the section alone."""
    old = md_path.read_text().split("\n") if md_path.exists() else []
    if heading in old:
        a = old.index(heading)
        b = next((i for i in range(a + 1, len(old)) if old[i].startswith("## ")), len(old))
    else:
        a = b = next((i for i, l in enumerate(old) if l.startswith("## How this file was made")), len(old))
    md_path.parent.mkdir(parents=True, exist_ok=True)
    md_path.write_text("\n".join(old[:a] + lines + old[b:]))


def machine_info(args, tools):
    def sh(cmd):
        try:
            return subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, check=True).stdout.strip()
        except Exception:
            return "?"
    model = "?"
    for line in sh(["lscpu"]).splitlines():
        if line.startswith("Model name"):
            model = line.split(":", 1)[1].strip()
    dirty = sh(["git", "status", "--porcelain", "--untracked-files=no"])
    return {"date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
            "machine": f"{model}, {os.cpu_count()} cores ({platform.machine()}, {platform.node()})",
            "commit": sh(["git", "rev-parse", "--short", "HEAD"]) + (" (working tree with uncommitted changes)" if dirty else ""),
            "tools": str(tools),
            "command": " ".join([sys.executable, "bench/cases.py"] + sys.argv[1:])}


def check_smoke(results):
    """What must hold even on tiny grids: errors fall under refinement where the method says so."""
    msgs = []
    tg, _ = results["tg"]
    a, b = sorted([r for r in tg if r["kernel"] == "ib4"], key=lambda r: r["n"])[:2]
    print(f"check: Taylor-Green grid error {a['n']}: {a['err']:.3e} -> {b['n']}: {b['err']:.3e}")
    if not b["err"] < 0.5 * a["err"]:
        msgs.append("Taylor-Green: the grid error does not fall by 2x from n = 8 to 16")
    if not b["probe_err"] < a["probe_err"]:
        msgs.append("Taylor-Green: the probe error does not fall from n = 8 to 16")
    mem, meta = results["membrane"]
    st = sorted([r for r in mem if r["mode"] == "static"], key=lambda r: r["nr"])
    print("check: membrane static errors " + ", ".join(f"nr {r['nr']}: {r['err']:.3e}" for r in st))
    if not all(r["converged"] for r in st):
        msgs.append("membrane static: a solve did not converge")
    if not all(x["err"] > y["err"] for x, y in zip(st, st[1:])):
        msgs.append("membrane static: the error does not fall under net refinement")
    ib = [r for r in mem if r["mode"] == "static-ib"]
    print("check: membrane static-ib " + ", ".join(f"{r['n']}^3: {r['signed']:+.3e} (at rest: {r['converged']})" for r in ib))
    if not all(r["converged"] and r["err"] < 0.1 for r in ib):
        msgs.append("membrane static-ib: not at rest, or more than 10 % from the reference")
    sph, _ = results["sphere"]
    print("check: sphere errors " + ", ".join(f"{r['n']}^3: {r['signed']:+.3e}" for r in sph))
    # The jump error is flat at 16^3-24^3 (docs/validation.md: 0.41 %, 0.42 %): no order to check there.
    if not all(r["err"] < 0.02 for r in sph):
        msgs.append("sphere: pressure jump more than 2 % from the spring balance")
    return msgs


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tools", default=str(ROOT / "build/tools"), help="folder with ibsolve and fibregen")
    ap.add_argument("--smoke", action="store_true", help="tiny grids, few steps; checks; report into --out")
    ap.add_argument("--out", help="report folder (default: docs/ for a full run; required with --smoke)")
    ap.add_argument("--work", help="work folder for the runs (default: a temporary one, removed unless --keep)")
    ap.add_argument("--keep", action="store_true", help="keep the work folder")
    ap.add_argument("--no-extras", action="store_true", help="skip threads, memory and skipping (the three cases only)")
    ap.add_argument("--only", choices=["stages", "static-mitral", "dynamic-mitral"],
                    help="run only this section and replace it in the existing report (the rest stays)")
    args = ap.parse_args()
    if args.smoke and not args.out:
        ap.error("--smoke needs --out DIR (the smoke report never goes into docs/)")
    out = Path(args.out) if args.out else ROOT / "docs"
    md_path = out / ("benchmarks-cases.md" if not args.smoke else "benchmarks-cases-smoke.md")
    fig_dir = out / "figures"
    work = Path(args.work) if args.work else Path(tempfile.mkdtemp(prefix="ib_cases_"))
    marker = work / ".bench-cases-work"
    if args.work and work.exists() and any(work.iterdir()):
        if not marker.exists():
            ap.error(f"--work {work}: not empty and not a folder of this script (no {marker.name}); refusing to clear it")
        shutil.rmtree(work)  # a fresh start: no network or wisdom left from an older build
    work.mkdir(parents=True, exist_ok=True)
    marker.touch()
    print(f"work folder: {work}", flush=True)
    t0 = time.time()
    try:
        R = Runner(args.tools, work, once=args.smoke)
        machine = machine_info(args, args.tools)
        machine["load average (1, 5, 15 min) at start"] = "%.2f, %.2f, %.2f" % os.getloadavg()
        results = {}
        if args.only == "stages":
            print("fibregen and ibpost stages", flush=True)
            st = stages(R, args.smoke)
            st.update(date=machine["date"], commit=machine["commit"], command=machine["command"])
            splice_section(md_path, STAGES_HEADING, stages_lines(st))
            print(f"wrote the stages section into {md_path} ({time.time() - t0:.0f} s)")
            msgs = check_stages(st) if args.smoke else []
            for m in msgs:
                print("FAILED: " + m)
            return 1 if msgs else 0
        valve_cases = {"static-mitral": case_static_mitral, "dynamic-mitral": case_dynamic_mitral}
        if args.only in valve_cases:
            case = valve_cases[args.only]
            print(args.only.replace("-", " "), flush=True)
            out_case = case.run_case(R, args.smoke)
            when = f"{machine['date']}, commit {machine['commit']}, `{machine['command']}`, load average at the start " \
                   f"{machine['load average (1, 5, 15 min) at start']}, at the end %.2f, %.2f, %.2f" % os.getloadavg()
            splice_section(md_path, case.HEADING, case.lines(*out_case, fig_dir, os.path.relpath(fig_dir, md_path.parent),
                                                             plot_front, fmt_g, when))
            print(f"wrote the {args.only} section into {md_path} ({time.time() - t0:.0f} s)")
            msgs = case.check(out_case[0]) if args.smoke else []
            for m in msgs:
                print("FAILED: " + m)
            return 1 if msgs else 0
        print("Taylor-Green", flush=True)
        results["tg"] = case_taylor_green(R, args.smoke)
        print("Laplace sphere", flush=True)
        sph_rows, sph_meta, sphere_one = case_sphere(R, args.smoke)
        results["sphere"] = (sph_rows, sph_meta)
        print("clamped membrane", flush=True)
        results["membrane"] = case_membrane(R, args.smoke)
        print("static mitral valve", flush=True)
        results["static_mitral"] = case_static_mitral.run_case(R, args.smoke)
        print("dynamic mitral valve", flush=True)
        results["dynamic_mitral"] = case_dynamic_mitral.run_case(R, args.smoke)
        if not args.no_extras and not args.smoke:
            print("threads, memory, skipping", flush=True)
            results["extras"] = extras(R, sphere_one, results["tg"][0], sph_rows)
        if not args.no_extras:
            print("fibregen and ibpost stages", flush=True)
            results["stages"] = stages(R, args.smoke)
            results["stages"].update(date=machine["date"], commit=machine["commit"], command=machine["command"])
        machine["load average (1, 5, 15 min) at end"] = "%.2f, %.2f, %.2f" % os.getloadavg()
        machine["ibsolve runs, total time"] = f"{R.count}, {time.time() - t0:.0f} s"
        write_report(args, machine, results, md_path, fig_dir)
        print(f"wrote {md_path} and {fig_dir}/cases_*.png ({time.time() - t0:.0f} s)")
        if args.smoke:
            msgs = check_smoke(results) + case_static_mitral.check(results["static_mitral"][0])
            msgs += case_dynamic_mitral.check(results["dynamic_mitral"][0])
            msgs += check_stages(results["stages"]) if "stages" in results else []
            for m in msgs:
                print("FAILED: " + m)
            return 1 if msgs else 0
        return 0
    except Failure as e:
        print(e, file=sys.stderr)
        return 1
    finally:
        if not args.work and not args.keep:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
