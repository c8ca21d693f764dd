#!/usr/bin/env bash
# The README's first command: installs what is missing, builds the three tools (Release)
# and runs the default example end to end. Usage: scripts/run-example.sh [EXAMPLE]
# (EXAMPLE is a folder under examples/, default: mitral). Results land in examples/EXAMPLE/out/.
set -euo pipefail
cd "$(dirname "$0")/.."
example=${1:-mitral}
[[ -x "examples/$example/run.sh" ]] || { echo "run-example: no examples/$example/run.sh" >&2; exit 2; }
bash scripts/install-deps.sh
jobs=${IB_JOBS:-$(nproc)}
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$jobs" --target fibregen ibsolve ibpost
export PATH="$PWD/build/tools:$PATH"
time bash "examples/$example/run.sh"
