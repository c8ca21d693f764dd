#!/usr/bin/env bash
# The trileaflet aortic valve (examples/aortic/README.md):
#   geometry/*.geo --gmsh--> out/*.msh --fibregen--> out/*.json --ibsolve--> out/<case>/
#   --ibpost--> out/<case>/post/
#
#   examples/aortic/run.sh [CASE ...]
#     quick (default)  2 ms of dynamics of the valve alone in a 40 mm box under a 2 kPa ramp
#     static           16 kPa closing pressure, structure-only static solve (Section 2.5.1)
#     flow1 .. flow4   one cycle of a flow setting in the tube; dynamic: all four
#
# Tools are taken from $IB_TOOLS, else from PATH, else from build/tools or build-*/tools of
# this checkout. A stage whose tool is missing is skipped with a message. Everything lands
# in examples/aortic/out/ (git-ignored).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
out="$here/out"
mkdir -p "$out"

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
say() { echo "== aortic: $*"; }

mesh() {  # mesh GEO OUT.msh [NAME VALUE ...]: gmsh CLI, fails on any gmsh error
  local geo=$1 msh=$2; shift 2
  local args=() log
  while (($#)); do args+=(-setnumber "$1" "$2"); shift 2; done
  log=$("$GMSH" -2 "$root/geometry/$geo" "${args[@]}" -format msh41 -o "$msh" 2>&1) || true
  if grep -q '^Error' <<<"$log" || [[ ! -s "$msh" ]]; then
    echo "$log" | grep '^Error' >&2; echo "run.sh: gmsh failed on $geo" >&2; exit 1
  fi
  say "meshed $geo -> ${msh#$here/}"
}

network() {  # network MESH CONFIG OUT.json [fibregen options]
  local msh=$1 cfg=$2 net=$3; shift 3
  if [[ -z "$FIBREGEN" ]]; then say "fibregen not built yet: skipping ${net#$here/}"; return 1; fi
  "$FIBREGEN" "$msh" --config "$here/$cfg" --output "$net" --vtk "${net%.json}.vtp" "$@"
}

solve_and_post() {  # solve_and_post SCENE CASE VALVE_NETWORK
  local scene=$1 case=$2 net=$3
  if [[ -z "$IBSOLVE" ]]; then say "ibsolve not built yet: skipping $case"; return 0; fi
  rm -rf "${out:?}/$case"
  say "ibsolve $scene -> out/$case"
  if ! "$IBSOLVE" "$here/$scene" --output "$out/$case"; then
    say "ibsolve failed on $scene (see above)"; return 1
  fi
  if [[ -z "$IBPOST" ]]; then say "ibpost not built yet: skipping the post-processing"; return 0; fi
  say "ibpost -> out/$case/post"
  "$IBPOST" "$net" "$out/$case" --output "$out/$case/post"
}

static_case() {
  # 16 kPa closing pressure (Section 2.5.1); gap 1.5 mm > 2 h at h = 40 mm / 64.
  mesh aortic_valve.geo "$out/valve_static.msh" mesh_size 0.5 gap 1.5
  network "$out/valve_static.msh" fibregen_valve.json "$out/valve_static.json" \
    --grid-spacing 6.25e-4 || return 0
  solve_and_post scene_static.json static "$out/valve_static.json"
}

quick_case() {
  # the static valve network, briefly in fluid: exercises every stage in about a minute
  if [[ ! -s "$out/valve_static.json" ]]; then
    mesh aortic_valve.geo "$out/valve_static.msh" mesh_size 0.5 gap 1.5
    network "$out/valve_static.msh" fibregen_valve.json "$out/valve_static.json" \
      --grid-spacing 6.25e-4 || return 0
  fi
  solve_and_post scene_quick.json quick "$out/valve_static.json"
}

dynamic_meshes() {
  [[ -s "$out/tube.json" ]] && return 0
  # gap 2.5 mm > 2 h at h = 80 mm / 72 (the dynamic grid, README)
  mesh aortic_valve.geo "$out/valve_dynamic.msh" mesh_size 0.8 gap 2.5
  mesh aortic_housing.geo "$out/housing.msh" mesh_size 0.55 gap 2.5
  # 160 mm box, periodic along z: one mesh row short, so the two end rings do not coincide
  mesh tube.geo "$out/tube.msh" mesh_size 1.1 length 158.9
  network "$out/valve_dynamic.msh" fibregen_valve.json "$out/valve_dynamic.json" \
    --grid-spacing 1.1111e-3 || return 1
  network "$out/housing.msh" fibregen_housing.json "$out/housing.json" || return 1
  network "$out/tube.msh" fibregen_tube.json "$out/tube.json" || return 1
}

dynamic_case() {
  dynamic_meshes || return 0
  solve_and_post "scene_$1.json" "$1" "$out/valve_dynamic.json"
}

cases=("$@")
((${#cases[@]})) || cases=(quick)
for c in "${cases[@]}"; do
  case $c in
    quick) quick_case ;;
    static) static_case ;;
    flow1|flow2|flow3|flow4) dynamic_case "$c" ;;
    dynamic) for f in flow1 flow2 flow3 flow4; do dynamic_case "$f"; done ;;
    *) echo "usage: $0 [quick|static|flow1|flow2|flow3|flow4|dynamic ...]" >&2; exit 2 ;;
  esac
done
say "results in ${out}"
