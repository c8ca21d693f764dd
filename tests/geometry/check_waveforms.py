#!/usr/bin/python3
"""Checks the flow waveforms of the dynamic examples (examples/{aortic,mitral}/flow*.csv)
against Sections 2.4 and 3.2.1: mean flow over the cycle equal to the setting (stroke volume
x rate), a period of 60/bpm, time in s sampled every 5 ms, and the described shape: a rapid
rise, a brief plateau, a further rise to the maximum, then a fall to zero with at least one
local minimum and one local maximum on the way; and make_waveforms.py's optional closing
back-flow lobe (its volume, the net flow, the shipped files without it, bad input). Prints
what it measured."""
import csv
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SETTINGS = {"flow1": (60, 60), "flow2": (70, 70), "flow3": (70, 90), "flow4": (80, 100)}

failures = 0
for valve in ("aortic", "mitral"):
    for name, (bpm, sv) in SETTINGS.items():
        path = os.path.join(ROOT, "examples", valve, f"{name}.csv")
        with open(path) as f:
            rows = list(csv.reader(f))
        header, data = rows[0], np.array(rows[1:], dtype=float)
        t, q = data[:, 0], data[:, 1]
        period = 60.0 / bpm
        mean = np.trapz(q, t) / period
        want = bpm * sv / 1000.0
        k_max = int(q.argmax())
        rate = np.diff(q) / np.diff(t)
        # plateau: after the initial rise and below 80 % of the peak, the slope drops below
        # 10 % of the initial rise's, and then at least doubles again on the way to the peak
        rise = rate[:k_max]
        i_first = int(rise[: max(1, len(rise) // 4)].argmax())
        first = rise[i_first]
        slow = [i for i in range(i_first, len(rise)) if rise[i] < 0.1 * first and q[i] < 0.8 * q[k_max]]
        plateau = bool(slow) and rise[slow[0]:].max() > 2 * max(rise[slow[0]], 1e-12)
        after = q[k_max:]
        d = np.diff(after)
        minima = sum(1 for i in range(1, len(d)) if d[i - 1] < 0 <= d[i] and after[i] > 0.05 * q.max())
        maxima = sum(1 for i in range(1, len(d)) if d[i - 1] > 0 >= d[i] and after[i] > 0.05 * q.max())
        ok = (header == ["time_s", "flow_l_per_min"] and abs(t[-1] - period) < 1e-3
              and np.allclose(np.diff(t)[:-1], 0.005) and abs(mean - want) < 1e-3 * want
              and q[0] == 0 and abs(q[-1]) < 1e-9 and (q >= 0).all() and plateau and minima >= 1 and maxima >= 1)
        print(f"[{'ok' if ok else 'FAIL'}] {valve}/{name}.csv: mean {mean:.4f} L/min (setting {want:.2f}), "
              f"period {t[-1]:.4f} s, peak {q.max():.2f} L/min at {t[k_max]:.3f} s, plateau {plateau}, "
              f"{minima} local minima and {maxima} local maxima after the peak")
        failures += not ok

# make_waveforms.py --closing-volume: a back-flow lobe of the asked volume right after the
# forward phase, the net flow per cycle still the setting; without it, the shipped files.
sys.path.insert(0, os.path.join(ROOT, "examples", "aortic"))
import make_waveforms  # noqa: E402

for valve in ("aortic", "mitral"):
    for name, (bpm, sv) in SETTINGS.items():
        t0, q0, period, want = make_waveforms.waveform(name, valve)
        with open(os.path.join(ROOT, "examples", valve, f"{name}.csv")) as f:
            shipped = np.array(list(csv.reader(f))[1:], dtype=float)[:, 1]
        same = np.allclose(np.round(q0, 4), shipped, atol=0, rtol=0)
        t, q, period, want = make_waveforms.waveform(name, valve, 3.0, 0.05)
        back = np.where(q < 0, q, 0.0)
        back_ml = -np.trapz(back, t) / 60.0 * 1000.0
        net = np.trapz(q, t) / period
        first_back = t[np.argmax(q < 0)]
        forward_done = (q[t < first_back] >= 0).all() and q[(t >= first_back - 0.005) & (t < first_back)].max() < 0.05 * q.max()
        ok = same and abs(back_ml - 3.0) < 0.05 * 3.0 and abs(net - want) < 5e-3 * want and forward_done
        print(f"[{'ok' if ok else 'FAIL'}] {valve}/{name} with a 3 ml closing lobe: back flow {back_ml:.3f} ml from "
              f"{first_back:.3f} s, net mean {net:.4f} L/min (setting {want:.2f}); without it equal to the shipped "
              f"file: {same}")
        failures += not ok

# Bad input: a clear error, a non-zero exit, no file written.
import subprocess  # noqa: E402
import tempfile  # noqa: E402

with tempfile.TemporaryDirectory() as d:
    r = subprocess.run([sys.executable, os.path.join(ROOT, "examples", "aortic", "make_waveforms.py"), "--valve", "mitral",
                        "--out", d, "--closing-volume", "-1"], capture_output=True, text=True)
    ok = r.returncode != 0 and "--closing-volume must be >= 0" in r.stderr and not os.listdir(d)
    print(f"[{'ok' if ok else 'FAIL'}] --closing-volume -1: exit {r.returncode}, {r.stderr.strip().splitlines()[-1]}")
    failures += not ok
sys.exit(1 if failures else 0)
