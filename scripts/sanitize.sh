#!/usr/bin/env bash
# The sanitizer stage of scripts/test.sh (issue 9; costs and the chosen subset in docs/hardening.md):
#  1. ASan + UBSan (build-asan/): the libraries' test programs and the fuzz corpus replays, then every
#     `fast` test among them. Not built there: the benches, hanctl and the tests that drive hanctl or node
#     (their code paths are the libraries', which run here; building hanctl again would cost more than
#     CI's time allows).
#  2. TSan (build-tsan/): the concurrency tests: the registry's writers and readers, the HTTP server
#     (I/O threads, the validator pool, shutdown) and concurrent copies of one episode (idempotency).
# Both use -O1 -g1 (line tables for the reports, half the compile time of -O2 -g). A finding fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
flags=(-DHAN_BUILD_BENCH=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG")
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}
stage() {  # stage NAME COMMAND...: runs it and prints its wall time (CI logs show what each stage costs)
  local name=$1 t0=$SECONDS
  shift
  "$@"
  echo "sanitize: $name took $((SECONDS - t0)) s"
}

asan_targets="eip712_core_tests eip712_typed_data_tests registry_merkle_tests registry_store_tests
  registry_crash_tests registry_crash_child test_robot_profile test_robot_fidelity test_robot_stand
  validator_motion_io_tests validator_motion_resample_tests validator_nnls_tests validator_stage1_tests test_zoo
  test_gate test_tracker test_determinism test_stage1_fit http_server_tests gateway_pipeline_tests
  fuzz_corpus_motion_csv fuzz_corpus_motion_json fuzz_corpus_typed_data fuzz_corpus_keystore fuzz_corpus_abi
  fuzz_corpus_rlp fuzz_corpus_merkle_proof fuzz_corpus_http fuzz_corpus_episode"
BUILD_DIR=build-asan BUILD_TARGETS="$asan_targets" stage "ASan + UBSan build" bash scripts/build.sh -DHAN_SANITIZE=ON "${flags[@]}"
# Tests of programs not built here are listed by CTest as <target>_NOT_BUILT.
stage "ASan + UBSan tests" ctest --test-dir build-asan --output-on-failure -j2 -L fast -E '_NOT_BUILT$'

tsan_targets="registry_store_tests http_server_tests gateway_pipeline_accept_tests"
BUILD_DIR=build-tsan BUILD_TARGETS="$tsan_targets" stage "TSan build" bash scripts/build.sh -DHAN_SANITIZE_THREAD=ON "${flags[@]}"
stage "TSan tests" ctest --test-dir build-tsan --output-on-failure -j2 -R '^(Concurrency\.|HttpServerTest\.|PipelineAccept\.ConcurrentCopies)'
