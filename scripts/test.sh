#!/usr/bin/env bash
# The README's test command (and CI's, .ci/run): set up, build, run every CTest test, then the sanitizer
# stage (scripts/sanitize.sh: the suite once more under ASan + UBSan in build-asan/, clang,
# each libFuzzer target for 10 s, the concurrency tests under TSan; what runs and its cost:
# docs/hardening.md). Pass `-L fast` etc. to select by label (the
# sanitizer stage always runs its own selection).
#   --no-sanitizers  skip the sanitizer stage (a quick local run; CI always runs it)
set -euo pipefail
cd "$(dirname "$0")/.."
sanitizers=1
args=()
for a in "$@"; do
  case $a in
    --no-sanitizers) sanitizers=0 ;;
    --sanitizers) sanitizers=1 ;;  # the default; kept so that older command lines still work
    *) args+=("$a") ;;
  esac
done
bash scripts/setup.sh
bash scripts/build.sh
(cd build && ctest --output-on-failure -j2 "${args[@]}")
if [ "$sanitizers" = 1 ]; then bash scripts/sanitize.sh; fi
