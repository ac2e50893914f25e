#!/usr/bin/env bash
# Builds one libFuzzer target with clang (ASan + UBSan) in build-fuzz/ and runs it for SECONDS on its kept
# corpus (tests/fuzz/corpus/TARGET/). New inputs go to build-fuzz/corpus/TARGET/ (copy the interesting
# ones into the kept corpus); crashes to build-fuzz/findings/TARGET/. Extra args go to libFuzzer. A unity
# build (as in scripts/sanitize.sh): 8 sources per compiler run, ~40 % of the CPU time of one run per source.
#   scripts/fuzz.sh motion_json 300          targets: motion_csv motion_json typed_data keystore abi rlp merkle_proof
#                                            http episode
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: scripts/fuzz.sh TARGET SECONDS [libFuzzer args]}
seconds=${2:?usage: scripts/fuzz.sh TARGET SECONDS [libFuzzer args]}
shift 2
CLANG=${CLANG:-clang-14}
CLANGXX=${CLANGXX:-clang++-14}
BUILD_DIR=${BUILD_DIR:-build-fuzz}
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(cd .. && pwd)}
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER="$CLANG" \
  -DCMAKE_CXX_COMPILER="$CLANGXX" -DHAN_FUZZ=ON -DHAN_BUILD_BENCH=OFF -DCMAKE_UNITY_BUILD=ON "${launcher[@]}" >/dev/null
cmake --build "$BUILD_DIR" -j2 --target "fuzz_$target"
mkdir -p "$BUILD_DIR/corpus/$target" "$BUILD_DIR/findings/$target"
exec "$BUILD_DIR/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$BUILD_DIR/findings/$target/" -print_final_stats=1 "$@" \
  "$BUILD_DIR/corpus/$target" "tests/fuzz/corpus/$target"
