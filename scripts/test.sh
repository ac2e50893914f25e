#!/usr/bin/env bash
# The README's test command: set up, build, run every CTest test. Pass `-L fast` etc. to select by label.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
cd build
ctest --output-on-failure -j2 "$@"
