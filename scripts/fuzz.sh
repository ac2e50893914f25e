#!/usr/bin/env bash
# Builds one libFuzzer target with clang (ASan + UBSan) in build-fuzz/ and runs it for SECONDS on its kept
# corpus (tests/fuzz/corpus/TARGET/, read only: libFuzzer writes new inputs into its FIRST corpus folder, so
# that one is build-fuzz/corpus/TARGET/; copy the interesting ones into the kept corpus); crashes go to
# build-fuzz/findings/TARGET/. Extra args go to libFuzzer. A unity build (as in scripts/sanitize.sh): 8
# sources per compiler run, ~40 % of the CPU time of one run per source.
#   scripts/fuzz.sh motion_json 300          targets: the folders of tests/fuzz/corpus/ (motion_csv motion_json
#                                            typed_data keystore abi rlp merkle_proof http episode)
#   FUZZ_NO_BUILD=1 BUILD_DIR=build-asan scripts/fuzz.sh rlp 10    runs a binary built already (CI's ASan
#                                            stage builds all nine in build-asan/, scripts/sanitize.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: scripts/fuzz.sh TARGET SECONDS [libFuzzer args]}
seconds=${2:?usage: scripts/fuzz.sh TARGET SECONDS [libFuzzer args]}
shift 2
BUILD_DIR=${BUILD_DIR:-build-fuzz}
if [ "${FUZZ_NO_BUILD:-0}" != 1 ]; then
  CLANGXX=${CLANGXX:-clang++-14}
  launcher=()
  if command -v ccache >/dev/null; then
    export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(cd .. && pwd)}
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$CLANGXX" -DHAN_FUZZ=ON \
    -DHAN_BUILD_BENCH=OFF -DCMAKE_UNITY_BUILD=ON "${launcher[@]}" >/dev/null
  cmake --build "$BUILD_DIR" -j2 --target "fuzz_$target"
fi
mkdir -p "$BUILD_DIR/corpus/$target" "$BUILD_DIR/findings/$target"
exec "$BUILD_DIR/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$BUILD_DIR/findings/$target/" -print_final_stats=1 "$@" \
  "$BUILD_DIR/corpus/$target" "tests/fuzz/corpus/$target"
