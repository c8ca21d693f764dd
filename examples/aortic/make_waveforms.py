#!/usr/bin/python3
"""Flow waveforms for the dynamic examples (Sections 2.4, 2.5.2, 3.2.1, 3.2.2).

Writes flow1.csv .. flow4.csv (columns time_s, flow_l_per_min; one cardiac cycle sampled
every 0.005 s, the rig's sampling interval) for the aortic or the mitral valve.

The paper gives the four settings only by their ends, 3.6 L/min (60 bpm x 60 ml) and
8.0 L/min (80 bpm x 100 ml); the two between are our choice: 70 bpm x 70 ml (4.9 L/min)
and 70 bpm x 90 ml (6.3 L/min). The experimental curves (Figs. 9a, 12a) are not tabulated,
so the shape is built from the text: "an initial and rapid increase; the flow rate then
levels off briefly before a further increase up to the maximum flow rate. These flow rates
approach zero with fluctuation over time, showing at least one local minimum and maximum
on the way (note Flow 4 decreases to zero much more rapidly)"; the mitral profiles are
"similar", with a secondary peak before closure. The forward-flow phase (ejection for the
aortic valve, filling for the mitral) lasts t_open; the rest of the cycle has zero flow.
Knots (fraction of t_open, fraction of the peak) are joined by smoothstep blends, so the
curve is C1, monotone between knots, and its plateau and local extrema sit exactly at the
knots. The peak is then scaled so that the cycle's mean flow (trapezoidal rule, as the
solver interpolates linearly) equals the setting: stroke volume x rate.

The shipped files have no back flow: the flow is zero after the forward phase, so nothing
pushes the leaflets shut (docs/validation.md, "The pressure drop is set by the grid"). With
--closing-volume V (ml), a closing back flow follows the forward phase: a negative half-sine
lobe of that volume over --closing-time (s) from where the forward flow ends, the forward
phase scaled up so that the net flow per cycle is still the setting. The paper's curves show
flow reversal at closure but are not tabulated; V is a choice (a few ml is the order of a
prosthesis's closing volume).

  /usr/bin/python3 make_waveforms.py --valve aortic|mitral [--out DIR] [--plot FILE.png]
                                     [--closing-volume ML --closing-time S]
"""
from __future__ import annotations

import argparse
import os
import sys

import numpy as np

DT = 0.005  # s, the rig's sampling interval (Section 2.4)

# name: (beats per minute, stroke volume [ml], forward-flow duration [s] per valve)
SETTINGS = {
    "flow1": (60, 60, {"aortic": 0.36, "mitral": 0.50}),
    "flow2": (70, 70, {"aortic": 0.34, "mitral": 0.45}),
    "flow3": (70, 90, {"aortic": 0.34, "mitral": 0.45}),
    "flow4": (80, 100, {"aortic": 0.30, "mitral": 0.40}),
}

# (fraction of t_open, fraction of the peak): rise, plateau, peak, fall, local min, local max, 0
KNOTS = {
    "aortic": [(0.0, 0.0), (0.06, 0.55), (0.12, 0.60), (0.35, 1.0), (0.60, 0.32), (0.68, 0.26),
               (0.78, 0.36), (1.0, 0.0)],
    "mitral": [(0.0, 0.0), (0.07, 0.50), (0.14, 0.55), (0.32, 1.0), (0.58, 0.30), (0.68, 0.24),
               (0.82, 0.45), (1.0, 0.0)],
}
# Flow 4 "decreases to zero much more rapidly": its fall is compressed.
KNOTS_FAST = {
    "aortic": [(0.0, 0.0), (0.07, 0.58), (0.13, 0.62), (0.38, 1.0), (0.55, 0.30), (0.62, 0.22),
               (0.68, 0.27), (0.85, 0.0), (1.0, 0.0)],
    "mitral": [(0.0, 0.0), (0.08, 0.55), (0.15, 0.60), (0.35, 1.0), (0.55, 0.32), (0.63, 0.25),
               (0.72, 0.40), (0.88, 0.0), (1.0, 0.0)],
}


def shape(s: np.ndarray, knots) -> np.ndarray:
    """Smoothstep blend through the knots; s in [0, 1] (fraction of t_open), 0 outside."""
    ks = np.array([k[0] for k in knots])
    kv = np.array([k[1] for k in knots])
    out = np.zeros_like(s)
    inside = (s >= 0) & (s <= 1)
    i = np.clip(np.searchsorted(ks, s[inside], side="right") - 1, 0, len(ks) - 2)
    t = (s[inside] - ks[i]) / (ks[i + 1] - ks[i])
    w = t * t * (3 - 2 * t)
    out[inside] = kv[i] + (kv[i + 1] - kv[i]) * w
    return out


def forward_end(knots) -> float:
    """The fraction of t_open where the forward flow ends: the first zero knot after the peak."""
    peak = max(range(len(knots)), key=lambda k: knots[k][1])
    return next(k[0] for k in knots[peak:] if k[1] == 0.0)


def waveform(name: str, valve: str, closing_volume_ml: float = 0.0, closing_time: float = 0.05):
    bpm, sv_ml, t_open = SETTINGS[name][0], SETTINGS[name][1], SETTINGS[name][2][valve]
    period = 60.0 / bpm
    n = int(round(period / DT))
    t = np.arange(n + 1) * DT
    t[-1] = period
    knots = KNOTS_FAST[valve] if name == "flow4" else KNOTS[valve]
    f = shape(t / t_open, knots)
    target_mean = sv_ml * bpm / 1000.0  # L/min
    # forward volume = stroke volume + closing volume, so that the net per cycle is the setting
    forward_mean = target_mean * (sv_ml + closing_volume_ml) / sv_ml
    f *= forward_mean / (np.trapz(f, t) / period)
    if closing_volume_ml > 0.0:
        t0 = forward_end(knots) * t_open
        lobe = (t > t0) & (t < t0 + closing_time)
        # a half-sine of amplitude A [L/min] over closing_time holds A/60 * 2 closing_time / pi litres
        amplitude = closing_volume_ml * 1e-3 * 60.0 * np.pi / (2.0 * closing_time)
        f[lobe] = -amplitude * np.sin(np.pi * (t[lobe] - t0) / closing_time)
    return t, f, period, target_mean


def local_extrema(f: np.ndarray):
    d = np.diff(f)
    mins = [i for i in range(1, len(d)) if d[i - 1] < 0 <= d[i]]
    maxs = [i for i in range(1, len(d)) if d[i - 1] > 0 >= d[i]]
    return mins, maxs


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--valve", choices=["aortic", "mitral"], required=True)
    ap.add_argument("--out", default=".")
    ap.add_argument("--plot", help="also draw the four curves into this PNG")
    ap.add_argument("--closing-volume", type=float, default=0.0, help="closing back flow [ml] (default 0: none)")
    ap.add_argument("--closing-time", type=float, default=0.05, help="its duration [s] (0.05)")
    a = ap.parse_args()
    if a.closing_volume < 0.0 or a.closing_time <= 0.0:
        ap.error("--closing-volume must be >= 0 and --closing-time > 0")
    curves = {}
    for name in SETTINGS:
        t, f, period, mean = waveform(name, a.valve, a.closing_volume, a.closing_time)
        path = os.path.join(a.out, f"{name}.csv")
        with open(path, "w") as fh:
            fh.write("time_s,flow_l_per_min\n")
            for ti, fi in zip(t, f):
                fh.write(f"{ti:.6g},{fi:.4f}\n")
        mins, maxs = local_extrema(f)
        got = np.trapz(f, t) / period
        print(f"{path}: period {period:.4f} s, mean {got:.4f} L/min (setting {mean:.2f}), "
              f"peak {f.max():.2f} L/min at {t[f.argmax()]:.3f} s, "
              f"{len(maxs)} local maxima, {len(mins)} local minima")
        curves[name] = (t, f)
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4))
        for name, (t, f) in curves.items():
            ax.plot(t, f, label=name)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("flow [L/min]")
        ax.set_title(f"{a.valve} flow waveforms (examples/{a.valve}/flow*.csv)")
        ax.legend()
        fig.tight_layout()
        fig.savefig(a.plot, dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main())
