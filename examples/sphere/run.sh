#!/usr/bin/env bash
# A prestressed sphere in fluid (examples/sphere/README.md):
#   geometry/sphere.geo --gmsh--> out/sphere.msh --fibregen--> out/sphere.json
#   --prestress.py--> out/sphere_prestressed.json --ibsolve--> out/results/ --ibpost--> out/results/post/
#
#   examples/sphere/run.sh            MESH_SIZE=1.0 (element size in mm)
#
# Tools are taken from $IB_TOOLS, else from PATH, else from build/tools or build-*/tools of
# this checkout (examples/pipeline.sh). Everything lands in examples/sphere/out/ (git-ignored).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
example=sphere
source "$here/../pipeline.sh"
mesh_size=${MESH_SIZE:-1.0}
[[ -n "$FIBREGEN" ]] || { echo "run.sh: fibregen not built" >&2; exit 1; }
[[ -n "$IBSOLVE" ]] || { echo "run.sh: ibsolve not built" >&2; exit 1; }

mesh sphere.geo "$out/sphere.msh" radius 8 mesh_size "$mesh_size"
"$FIBREGEN" "$out/sphere.msh" --config "$here/fibregen_sphere.json" --output "$out/sphere.json" \
  --grid-spacing 1.25e-3 --quiet
python3 "$here/prestress.py" "$out/sphere.json" "$out/sphere_prestressed.json" --factor 0.9
rm -rf "${out:?}/results"
say "ibsolve scene_sphere.json -> out/results"
"$IBSOLVE" "$here/scene_sphere.json" --output "$out/results" --threads "${IB_THREADS:-1}"
tail -n 1 "$out/results/probes.csv" | awk -F, '{ printf "== sphere: at t = %s s: p_in - p_out = %.4f Pa (Laplace 2T/R = 2.5 Pa for T = 0.01 N/m)\n", $1, $2 - $3 }'
if [[ -n "$IBPOST" ]]; then
  say "ibpost -> out/results/post"
  "$IBPOST" "$out/sphere_prestressed.json" "$out/results" --output "$out/results/post" --no-plots || say "ibpost failed"
fi
say "results in $out/results"
