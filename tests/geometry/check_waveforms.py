#!/usr/bin/python3
"""Checks the flow waveforms of the dynamic examples (examples/{aortic,mitral}/flow*.csv)
against Sections 2.4 and 3.2.1: mean flow over the cycle equal to the setting (stroke volume
x rate), a period of 60/bpm, time in s sampled every 5 ms, and the described shape: a rapid
rise, a brief plateau, a further rise to the maximum, then a fall to zero with at least one
local minimum and one local maximum on the way. Prints what it measured."""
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
sys.exit(1 if failures else 0)
