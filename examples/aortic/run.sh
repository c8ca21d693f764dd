#!/usr/bin/env bash
# The trileaflet aortic valve (examples/aortic/README.md):
#   geometry/*.geo --gmsh--> out/*.msh --fibregen--> out/*.json --ibsolve--> out/<case>/
#   --ibpost--> out/<case>/post/
#
#   examples/aortic/run.sh [CASE ...]
#     quick (default)  2 ms of dynamics of the valve alone in a 40 mm box under a 2 kPa ramp
#     static           16 kPa closing pressure, structure-only static solve (Section 2.5.1)
#     static-bending   the same with bending beams, where the example has fibregen_valve_bending.json
#     static-two-level the static case started from the same valve solved on a 1 mm mesh first
#                      (where the example has scene_static_two_level.json)
#     static-ib        16 kPa on the valve in fluid at rest, the paper's static method
#                      (where the example has scene_static_ib.json)
#     flow1 .. flow4   one cycle of a flow setting in the tube; dynamic: all four
#
# Tools are taken from $IB_TOOLS, else from PATH, else from build/tools or build-*/tools of
# this checkout (examples/pipeline.sh). A stage whose tool is missing is skipped with a
# message. Everything lands in examples/aortic/out/ (git-ignored). IB_THREADS=2 for two threads;
# IB_FFT_PLANNING=estimate|measure|patient (default: patient for the flow cycles, else measure).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
example=aortic
valve_geo=aortic_valve.geo
housing_geo=aortic_housing.geo
static_spacing=6.25e-4  # the static and quick box: 40 mm / 64
source "$here/../valve_cases.sh"
run_valve_cases "$@"
