# Shared by the examples' run.sh scripts (source it; not run on its own): where the tools
# are and the four stages gmsh -> fibregen -> ibsolve -> ibpost, each failing loudly.
#
# The caller sets `here` (its folder) and `example` (its name) and sources this file.
# Tools are taken from $IB_TOOLS, else from PATH, else from build/tools or build-*/tools of
# this checkout. A stage whose tool is missing is skipped with a message. Everything lands
# in $here/out/ (git-ignored).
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
say() { echo "== $example: $*"; }

mesh() {  # mesh GEO OUT.msh [NAME VALUE ...]: gmsh CLI on geometry/GEO, fails on any gmsh error
  local geo=$1 msh=$2; shift 2
  local args=() log
  while (($#)); do args+=(-setnumber "$1" "$2"); shift 2; done
  log=$("$GMSH" -2 "$root/geometry/$geo" "${args[@]}" -format msh41 -o "$msh" 2>&1) || true
  if grep -q '^Error' <<<"$log" || [[ ! -s "$msh" ]]; then
    rm -f "$msh"  # gmsh writes a mesh even after an error: leave no half-made output
    echo "$log" | grep '^Error' >&2; echo "run.sh: gmsh failed on $geo" >&2; exit 1
  fi
  say "meshed $geo -> ${msh#"$here"/}"
}

network() {  # network MESH CONFIG OUT.json [fibregen options]: also writes OUT.vtp for ParaView
  local msh=$1 cfg=$2 net=$3; shift 3
  if [[ -z "$FIBREGEN" ]]; then say "fibregen not built yet: skipping ${net#"$here"/}"; return 1; fi
  "$FIBREGEN" "$msh" --config "$here/$cfg" --output "$net" --vtk "${net%.json}.vtp" "$@"
}

solve_and_post() {  # solve_and_post SCENE CASE NETWORK [ibpost options]: out/CASE, out/CASE/post
  # FFT plans: $IB_FFT_PLANNING, else measure (docs/benchmarks.md: patient plans cut a flow
  # cycle's FFT time by a quarter for ~8 s of planning once per grid, kept in the wisdom file)
  local scene=$1 case=$2 net=$3; shift 3
  if [[ -z "$IBSOLVE" ]]; then say "ibsolve not built yet: skipping $case"; return 0; fi
  rm -rf "${out:?}/$case"
  say "ibsolve $scene -> out/$case"
  if ! "$IBSOLVE" "$here/$scene" --output "$out/$case" --threads "${IB_THREADS:-1}" \
    --fft-planning "${IB_FFT_PLANNING:-measure}"; then
    say "ibsolve failed on $scene (see above)"; return 1
  fi
  if [[ -z "$IBPOST" ]]; then say "ibpost not built yet: skipping the post-processing"; return 0; fi
  say "ibpost -> out/$case/post"
  "$IBPOST" "$net" "$out/$case" --output "$out/$case/post" "$@"
}
