#!/usr/bin/env bash
# Clamped flat membranes under 16 kPa (examples/membrane/README.md):
#   geometry/membrane_*.geo --gmsh--> out/*.msh --fibregen--> out/*.json --ibsolve--> out/<case>/
#   --ibpost--> out/<case>/post/
#
#   examples/membrane/run.sh [CASE ...]   CASE: square (default), circle, both
#   MESH_SIZE=0.25 examples/membrane/run.sh square     (element size in mm, default 0.5)
#
# Tools are taken from $IB_TOOLS, else from PATH, else from build/tools or build-*/tools of
# this checkout. A stage whose tool is missing is skipped with a message. Everything lands
# in examples/membrane/out/ (git-ignored).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
out="$here/out"
mkdir -p "$out"
mesh_size=${MESH_SIZE:-0.5}

find_tool() {  # prints the path of tool $1, or nothing
  local t=$1 d
  if [[ -n "${IB_TOOLS:-}" && -x "$IB_TOOLS/$t" ]]; then echo "$IB_TOOLS/$t"; return; fi
  if command -v "$t" >/dev/null 2>&1; then command -v "$t"; return; fi
  for d in "$root/build" "$root"/build-*; do
    if [[ -x "$d/tools/$t" ]]; then echo "$d/tools/$t"; return; fi
  done
}
GMSH=$(command -v gmsh || true)
FIBREGEN=$(find_tool fibregen)
IBSOLVE=$(find_tool ibsolve)
IBPOST=$(find_tool ibpost)
[[ -n "$GMSH" ]] || { echo "run.sh: gmsh not found (apt-get install gmsh)" >&2; exit 1; }
say() { echo "== membrane: $*"; }

run_case() {  # run_case square|circle
  local shape=$1 msh="$out/$1.msh" net="$out/$1.json" log
  log=$("$GMSH" -2 "$root/geometry/membrane_$shape.geo" -setnumber mesh_size "$mesh_size" \
        -format msh41 -o "$msh" 2>&1) || true
  if grep -q '^Error' <<<"$log" || [[ ! -s "$msh" ]]; then
    echo "$log" | grep '^Error' >&2; echo "run.sh: gmsh failed on membrane_$shape.geo" >&2; exit 1
  fi
  say "meshed membrane_$shape.geo (mesh_size $mesh_size mm) -> out/$shape.msh"
  if [[ -z "$FIBREGEN" ]]; then say "fibregen not built yet: skipping $shape"; return 0; fi
  "$FIBREGEN" "$msh" --config "$here/fibregen_$shape.json" --output "$net" --vtk "$out/$shape.vtp"
  if [[ -z "$IBSOLVE" ]]; then say "ibsolve not built yet: skipping the solve"; return 0; fi
  rm -rf "${out:?}/$shape"
  say "ibsolve scene_$shape.json -> out/$shape"
  "$IBSOLVE" "$here/scene_$shape.json" --output "$out/$shape" || { say "ibsolve failed"; return 1; }
  if [[ -z "$IBPOST" ]]; then say "ibpost not built yet: skipping the post-processing"; return 0; fi
  say "ibpost -> out/$shape/post"
  "$IBPOST" "$net" "$out/$shape" --output "$out/$shape/post"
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
