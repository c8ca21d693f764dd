# Shared by examples/aortic/run.sh and examples/mitral/run.sh (source it after setting
# `here`, `example` and the variables below): the quick, static and dynamic cases of a valve.
#   valve_geo, housing_geo     geometry/*.geo of the valve and its housing
#   static_spacing             grid spacing h [m] of the static/quick box (fibregen's gap check)
# shellcheck source=pipeline.sh
source "$(dirname "${BASH_SOURCE[0]}")/pipeline.sh"

static_network() {
  # gap 1.5 mm > 2 h at the static box's spacing
  [[ -s "$out/valve_static.json" ]] && return 0
  mesh "$valve_geo" "$out/valve_static.msh" mesh_size 0.5 gap 1.5
  network "$out/valve_static.msh" fibregen_valve.json "$out/valve_static.json" \
    --grid-spacing "$static_spacing"
}

static_case() {  # 16 kPa closing pressure, structure only (Section 2.5.1)
  rm -f "$out/valve_static.json"
  static_network || return 0
  solve_and_post scene_static.json static "$out/valve_static.json"
}

static_bending_case() {  # as static_case, on the network with bending beams (where the example has one)
  [[ -s "$here/fibregen_valve_bending.json" ]] || { say "no fibregen_valve_bending.json: no static-bending case"; return 0; }
  [[ -s "$out/valve_static.msh" ]] || mesh "$valve_geo" "$out/valve_static.msh" mesh_size 0.5 gap 1.5
  network "$out/valve_static.msh" fibregen_valve_bending.json "$out/valve_static_bending.json" \
    --grid-spacing "$static_spacing" || return 0
  solve_and_post scene_static_bending.json static_bending "$out/valve_static_bending.json"
}

static_two_level_case() {  # as static_case, started from the same valve solved on a 1 mm mesh first
  [[ -s "$here/scene_static_two_level.json" ]] || { say "no scene_static_two_level.json: no static-two-level case"; return 0; }
  static_network || return 0
  mesh "$valve_geo" "$out/valve_static_coarse.msh" mesh_size 1.0 gap 1.5
  network "$out/valve_static_coarse.msh" fibregen_valve.json "$out/valve_static_coarse.json" \
    --grid-spacing "$static_spacing" || return 0
  solve_and_post scene_static_coarse.json static_coarse "$out/valve_static_coarse.json" || return 0
  solve_and_post scene_static_two_level.json static_two_level "$out/valve_static.json"
}

static_ib_case() {  # 16 kPa in fluid at rest, the paper's static method (where the example has scene_static_ib.json)
  [[ -s "$here/scene_static_ib.json" ]] || { say "no scene_static_ib.json: no static-ib case"; return 0; }
  static_network || return 0
  solve_and_post scene_static_ib.json static_ib "$out/valve_static.json"
}

quick_case() {  # the static valve network, briefly in fluid: exercises every stage
  static_network || return 0
  solve_and_post scene_quick.json quick "$out/valve_static.json"
}

dynamic_meshes() {
  [[ -s "$out/tube.json" ]] && return 0
  # gap 2.5 mm > 2 h at h = 80 mm / 72 (the dynamic grid, README)
  mesh "$valve_geo" "$out/valve_dynamic.msh" mesh_size 0.8 gap 2.5
  mesh "$housing_geo" "$out/housing.msh" mesh_size 0.55 gap 2.5
  # 160 mm box, periodic along z: one mesh row short, so the two end rings do not coincide
  mesh tube.geo "$out/tube.msh" mesh_size 1.1 length 158.9
  network "$out/valve_dynamic.msh" fibregen_valve.json "$out/valve_dynamic.json" \
    --grid-spacing 1.1111e-3 || return 1
  network "$out/housing.msh" fibregen_housing.json "$out/housing.json" || return 1
  network "$out/tube.msh" fibregen_tube.json "$out/tube.json" || return 1
}

dynamic_case() {  # dynamic_case flowN: one cycle of that flow setting in the tube
  dynamic_meshes || return 0
  IB_FFT_PLANNING=${IB_FFT_PLANNING:-patient} solve_and_post "scene_$1.json" "$1" "$out/valve_dynamic.json"
}

run_valve_cases() {  # run_valve_cases [CASE ...] (default: quick)
  local cases=("$@") c f
  ((${#cases[@]})) || cases=(quick)
  for c in "${cases[@]}"; do
    case $c in
      quick) quick_case ;;
      static) static_case ;;
      static-bending) static_bending_case ;;
      static-two-level) static_two_level_case ;;
      static-ib) static_ib_case ;;
      flow1|flow2|flow3|flow4) dynamic_case "$c" ;;
      dynamic) for f in flow1 flow2 flow3 flow4; do dynamic_case "$f"; done ;;
      *) echo "usage: $0 [quick|static|static-bending|static-two-level|static-ib|flow1|flow2|flow3|flow4|dynamic ...]" >&2; exit 2 ;;
    esac
  done
  say "results in ${out}"
}
