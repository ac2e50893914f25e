#!/usr/bin/env bash
# Configures and builds into build/ with two jobs (CI machines have two cores). Extra args go to cmake.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHAN_WERROR=ON "$@" >/dev/null
cmake --build build -j2
