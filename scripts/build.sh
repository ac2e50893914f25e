#!/usr/bin/env bash
# Configures and builds into build/ with two jobs (CI machines have two cores). Extra args go to cmake.
# BUILD_DIR overrides the folder (e.g. build-asan); BUILD_TARGETS builds only those targets (space-separated);
# ccache is used when installed (several worktrees share it).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(cd .. && pwd)}
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHAN_WERROR=ON "${launcher[@]}" "$@" >/dev/null
targets=()
for t in ${BUILD_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$BUILD_DIR" -j2 "${targets[@]}"
