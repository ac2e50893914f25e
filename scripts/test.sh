#!/usr/bin/env bash
# The README's test command (and CI's, .ci/run): set up, build, run every CTest test. Pass `-L fast` etc.
# to select by label.
#   --sanitizers  then run scripts/sanitize.sh: the libraries' fast tests under ASan + UBSan (build-asan/)
#                 and the concurrency tests under TSan (build-tsan/). Not yet CI's default: its cost on a
#                 2-core machine is unmeasured (docs/hardening.md, "Sanitizers in CI").
set -euo pipefail
cd "$(dirname "$0")/.."
sanitizers=0
args=()
for a in "$@"; do
  if [ "$a" = --sanitizers ]; then sanitizers=1; else args+=("$a"); fi
done
bash scripts/setup.sh
bash scripts/build.sh
(cd build && ctest --output-on-failure -j2 "${args[@]}")
if [ "$sanitizers" = 1 ]; then bash scripts/sanitize.sh; fi
