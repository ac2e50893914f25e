#!/usr/bin/env bash
# The README's test command: set up, build, run every CTest test. Pass `-L fast` etc. to select by label.
#   --sanitizers  also build the suite with ASan + UBSan in build-asan/ and run its fast tests, and the
#                 concurrency tests under TSan in build-tsan/ (opt-in: about 20 extra minutes on 2 cores,
#                 see docs/fuzzing.md, too much for CI's 30-minute limit on top of the normal run).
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
if [ "$sanitizers" = 1 ]; then
  BUILD_DIR=build-asan bash scripts/build.sh -DHAN_SANITIZE=ON -DHAN_BUILD_BENCH=OFF
  (cd build-asan && ctest --output-on-failure -j2 -L fast)
  BUILD_DIR=build-tsan BUILD_TARGETS=registry_store_tests bash scripts/build.sh -DHAN_SANITIZE_THREAD=ON \
    -DHAN_BUILD_BENCH=OFF
  (cd build-tsan && ctest --output-on-failure -j2 -R 'Concurrency\.')
fi
