#!/usr/bin/env python3
"""Shortens every segment's rest length of a fibre network (JSON) by a factor, so that the
network is in tension in its initial shape: a closed sphere then holds a pressure jump
2T/R (Laplace). Standard library only.

    prestress.py IN.json OUT.json [--factor 0.9]
"""
import argparse
import json
import os
import sys

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("input")
ap.add_argument("output")
ap.add_argument("--factor", type=float, default=0.9, help="rest length multiplier, in (0, 1] (default 0.9)")
args = ap.parse_args()
if not 0.0 < args.factor <= 1.0:
    sys.exit(f"prestress.py: --factor must be in (0, 1], got {args.factor}")
with open(args.input) as f:
    net = json.load(f)
if net.get("format") != "fibre-network":
    sys.exit(f"prestress.py: {args.input} is not a fibre-network file")
for s in net["segments"]:
    s[3] *= args.factor  # [i, j, stiffness, rest_length]
tmp = args.output + ".tmp"
with open(tmp, "w") as f:
    json.dump(net, f)
os.replace(tmp, args.output)
print(f"prestress.py: {len(net['segments'])} rest lengths x {args.factor} -> {args.output}")
