#!/usr/bin/env bash
# The sanitizer stage of scripts/test.sh (issue 9; what runs where, why, and its measured cost:
# docs/hardening.md, "Sanitizers in CI"):
#  1. ASan + UBSan + LeakSanitizer (build-asan/, clang-14 with libFuzzer's coverage instrumentation,
#     -DHAN_FUZZ=ON; CI's default): the test programs of eip712, registry and validator (the validator's gate,
#     tracker, zoo and real-motion tests included), the gateway pipeline tests (accept paths included), the
#     nine fuzz-corpus replays, hanctl with its CLI tests (crypto, zoo, hostile JSON, log/db on both backends,
#     hash-motion, validate, eval), the HTTP server tests, and the node tests (they drive build-asan's
#     hanctl; node_openapi_routes reads http_route_table), the chain, anchoring and quorum tests (a real
#     local EVM node), the HTTP client's tests, then every test of theirs, every label;
#     not node_multi_instance_pg_e2e (below).
#     The same build gives the nine libFuzzer binaries, and each then fuzzes for FUZZ_SECONDS (default 10)
#     from its kept corpus, two at a time (so a fuzz target that stops building, or a finding within seconds,
#     fails CI).
#  2. TSan (build-tsan/, gcc; CI's default too): the programs holding the concurrency tests, then those
#     tests: the registry's writers and readers, the HTTP server (I/O threads, the validator pool, shutdown)
#     and concurrent copies of one episode through the pipeline (idempotency).
#     SANITIZE_STAGES picks the stages (default "asan tsan").
# Both are unity builds at -O1 -g1: one compiler run per 8 sources (the heavy headers, Boost, nlohmann,
# gtest, MuJoCo, are parsed once per batch; a third of the CPU time of one run per source) and line tables
# only, which is what the reports need. A finding fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
stages=${SANITIZE_STAGES:-asan tsan}
flags=(-DHAN_BUILD_BENCH=OFF -DCMAKE_UNITY_BUILD=ON "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG")
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}
stage() {  # stage NAME COMMAND...: runs it and prints its wall time (CI logs show what each stage costs)
  local name=$1 t0=$SECONDS
  shift
  "$@"
  echo "sanitize: $name took $((SECONDS - t0)) s"
}

if [[ " $stages " == *" asan "* ]]; then
  # contracts_abi_current is left out: it runs no C++ at all.
  asan_targets="eip712_core_tests eip712_typed_data_tests registry_merkle_tests registry_store_tests
    registry_file_tests registry_crash_child registry_crash_tests registry_multi_writer_tests test_robot_profile
    test_robot_fidelity test_robot_stand validator_motion_io_tests validator_motion_resample_tests
    validator_nnls_tests validator_stage1_tests test_stage1_fit test_tracker test_gate test_determinism test_zoo
    test_zoo_confusion test_real_motion gateway_pipeline_tests fuzz_corpus_motion_csv fuzz_corpus_motion_json
    fuzz_corpus_typed_data fuzz_corpus_keystore fuzz_corpus_abi fuzz_corpus_rlp fuzz_corpus_merkle_proof
    hanctl hanctl_crypto_tests hanctl_zoo_tests hanctl_hostile_json_tests registry_cli_tests
    validator_motion_cli_tests test_gate_cli test_eval http_server_tests gateway_pipeline_accept_tests
    fuzz_corpus_http fuzz_corpus_episode chain_e2e_tests quorum_e2e_tests quorum_unit_tests anchor_e2e_tests
    http_client_tests hanctl_operator_tests http_route_table"
  fuzz_targets=$(cd tests/fuzz/corpus && echo */ | tr -d /)
  fuzz_binaries=$(for t in $fuzz_targets; do echo "fuzz_$t"; done)
  # HAN_FUZZ=ON: ASan + UBSan and -fsanitize=fuzzer-no-link everywhere (clang); the test programs run with
  # the sanitizer runtime's no-op coverage callbacks. Not -Werror: clang's warnings are not gcc's, and the
  # normal build (gcc, -Werror) is the one whose warnings gate a change.
  BUILD_DIR=build-asan BUILD_TARGETS="$asan_targets $fuzz_binaries" stage "ASan + UBSan build (clang)" \
    bash scripts/build.sh -DHAN_WERROR=OFF -DCMAKE_CXX_COMPILER="${CLANGXX:-clang++-14}" -DHAN_FUZZ=ON "${flags[@]}"
  # CTest lists the cases of gtest programs not built here as <target>_NOT_BUILT; the other tests of
  # programs not built here are named (the node tests run build-asan's hanctl). Novelty.ApproximateIndexAgreesWithBruteForce is left out: ASan
  # reports a 4-byte read past a link list inside Debian's hnswlib 0.6.2 (hnswalg.h:214, the SSE prefetch
  # of the next neighbour after the last one; docs/hardening.md, "Findings"), not in our code.
  # node_multi_instance_pg_e2e runs in the normal stage only: 600 gate runs in three ASan servers (405 CPU-s,
  # as much as the other 375 tests together; 170 s of the gcc stage's 288 s on a fresh clone); the code it drives, hanctl serve and the PostgreSQL store with
  # writers that conflict, runs under ASan in node_http_e2e and the pg.* suites (pg.MultiWriter, pg.Crash,
  # pg.CliTest). What it adds is the multi-instance protocol, which the normal stage checks.
  stage "ASan + UBSan tests" ctest --test-dir build-asan --output-on-failure -j2 \
    -E '_NOT_BUILT$|^contracts_abi|^Novelty\.ApproximateIndexAgreesWithBruteForce$|^node_multi_instance_pg_e2e$'
  # New inputs go to build-asan/corpus/T/ (libFuzzer writes into its first corpus folder), never into the
  # kept corpus; a fixed seed, so that a finding shows again when the stage is rerun on the same machine.
  export FUZZ_SECONDS=${FUZZ_SECONDS:-10}
  fuzz_one() {  # fuzz_one TARGET: its summary line, or its log's end and a failure on any finding
    local log="build-asan/fuzz_$1.log"
    if BUILD_DIR=build-asan FUZZ_NO_BUILD=1 bash scripts/fuzz.sh "$1" "$FUZZ_SECONDS" -seed=1 >"$log" 2>&1; then
      echo "fuzz_$1: $(grep -m1 -o 'DONE.*' "$log") $(grep -o 'number_of_executed_units: [0-9]*' "$log")"
    else
      tail -n 60 "$log"
      echo "fuzz_$1: FAILED (log: $log, input: build-asan/findings/$1/)"
      return 1
    fi
  }
  export -f fuzz_one
  stage "libFuzzer, ${FUZZ_SECONDS} s per target" \
    xargs -P2 -n1 bash -c 'fuzz_one "$1"' _ <<<"$fuzz_targets"
fi

if [[ " $stages " == *" tsan "* ]]; then
  tsan_targets="registry_store_tests http_server_tests gateway_pipeline_accept_tests"
  BUILD_DIR=build-tsan BUILD_TARGETS="$tsan_targets" stage "TSan build" \
    bash scripts/build.sh -DHAN_SANITIZE_THREAD=ON "${flags[@]}"
  # Tests of programs not built here are listed by CTest as <target>_NOT_BUILT; the filter skips them.
  stage "TSan tests" ctest --test-dir build-tsan --output-on-failure -j2 \
    -R '^(Concurrency\.|HttpServerTest\.|PipelineAccept\.ConcurrentCopies)'
fi
