#!/usr/bin/env bash
# Clamped flat membranes under 16 kPa (examples/membrane/README.md):
#   geometry/membrane_*.geo --gmsh--> out/*.msh --fibregen--> out/*.json --ibsolve--> out/<case>/
#   --ibpost--> out/<case>/post/
#
#   examples/membrane/run.sh [CASE ...]   CASE: square (default), circle, both
#   MESH_SIZE=0.25 examples/membrane/run.sh square     (element size in mm, default 0.5)
#
# Tools are taken from $IB_TOOLS, else from PATH, else from build/tools or build-*/tools of
# this checkout (examples/pipeline.sh). A stage whose tool is missing is skipped with a message. Everything lands
# in examples/membrane/out/ (git-ignored).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
example=membrane
source "$here/../pipeline.sh"
mesh_size=${MESH_SIZE:-0.5}

run_case() {  # run_case square|circle
  local shape=$1
  mesh "membrane_$shape.geo" "$out/$shape.msh" mesh_size "$mesh_size"
  network "$out/$shape.msh" "fibregen_$shape.json" "$out/$shape.json" || return 0
  solve_and_post "scene_$shape.json" "$shape" "$out/$shape.json"
}

cases=("$@")
((${#cases[@]})) || cases=(square)
for c in "${cases[@]}"; do
  case $c in
    square|circle) run_case "$c" ;;
    both) run_case square; run_case circle ;;
    *) echo "usage: $0 [square|circle|both ...]" >&2; exit 2 ;;
  esac
done
say "results in ${out}"
