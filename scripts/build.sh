#!/usr/bin/env bash
# Configures and builds into build/ with two jobs (CI machines have two cores). Extra args go to cmake.
# BUILD_DIR overrides the folder (e.g. build-asan); BUILD_TARGETS builds only those targets (space-separated);
# ccache is used when installed (several worktrees share it). A unity build (CMake's default batches of 8
# sources: the heavy headers, Boost, nlohmann, gtest, MuJoCo, are parsed once per batch; measured cost in
# docs/hardening.md); pass -DCMAKE_UNITY_BUILD=OFF for one compiler run per source.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(cd .. && pwd)}
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHAN_WERROR=ON -DCMAKE_UNITY_BUILD=ON "${launcher[@]}" "$@" >/dev/null
targets=()
for t in ${BUILD_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$BUILD_DIR" -j2 "${targets[@]}"
