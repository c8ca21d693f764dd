"""Small pieces the whole-case study scripts in bench/ share (bending_study.py,
orientation_study.py, mitral_opening.py)."""
from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import numpy as np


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
