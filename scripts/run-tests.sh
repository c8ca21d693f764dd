#!/usr/bin/env bash
# Installs what is missing, builds (Release, warnings as errors) and runs the test suite
# without the slow validation runs. This is the README's second command and all of .ci/run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=${IB_JOBS:-$(nproc)}
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DIB_WERROR=ON
cmake --build build -j "$jobs"
ctest --test-dir build -LE slow --output-on-failure -j "$jobs"
