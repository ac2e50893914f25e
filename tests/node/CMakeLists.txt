# The independent cross-check against ethers@6, @metamask/eth-sig-util and viem (npm ci at the repo root).
# It fails loudly, never skips, when node or node_modules is missing.
find_program(HAN_NODE node)
if(HAN_NODE)
  add_test(NAME node_crosscheck
           COMMAND ${HAN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/crosscheck.mjs $<TARGET_FILE:hanctl> --docs 320 --seed 712)
else()
  add_test(NAME node_crosscheck
           COMMAND sh -c "echo 'node_crosscheck: FAILED: node is not installed (run scripts/setup.sh)' >&2; exit 1")
endif()
set_tests_properties(node_crosscheck PROPERTIES LABELS "node;slow" TIMEOUT 300)

# --- HTTP end-to-end (g-http): the real `hanctl serve` on a free loopback port, checked with ethers,
# eth-sig-util and an independent RFC 9162 verifier. Each runs few gate runs (short motions where it can).
foreach(t http_e2e http_bad_input_e2e http_idempotency_e2e http_overload_e2e http_metrics_e2e multi_instance_pg_e2e
          example_client_e2e)
  if(HAN_NODE)
    add_test(NAME node_${t} COMMAND ${HAN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/${t}.mjs $<TARGET_FILE:hanctl>)
  else()
    add_test(NAME node_${t} COMMAND sh -c "echo 'node_${t}: FAILED: node is not installed (run scripts/setup.sh)' >&2; exit 1")
  endif()
  set_tests_properties(node_${t} PROPERTIES LABELS "node;slow" TIMEOUT 600)
endforeach()

# docs/openapi.yaml against the route table (no server, no gate run): every route documented, nothing else.
if(HAN_NODE)
  add_test(NAME node_openapi_routes COMMAND ${HAN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/openapi_routes.mjs $<TARGET_FILE:http_route_table>)
else()
  add_test(NAME node_openapi_routes COMMAND sh -c "echo 'node_openapi_routes: FAILED: node is not installed (run scripts/setup.sh)' >&2; exit 1")
endif()
set_tests_properties(node_openapi_routes PROPERTIES LABELS "node;fast" TIMEOUT 60)
# --- end HTTP end-to-end ---

# --- secret hygiene (issue 9): the e2e flow with known secrets, then every log, answer and file searched ---
if(HAN_NODE)
  add_test(NAME node_secret_hygiene_e2e
           COMMAND ${HAN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/secret_hygiene_e2e.mjs $<TARGET_FILE:hanctl>)
else()
  add_test(NAME node_secret_hygiene_e2e
           COMMAND sh -c "echo 'node_secret_hygiene_e2e: FAILED: node is not installed (run scripts/setup.sh)' >&2; exit 1")
endif()
set_tests_properties(node_secret_hygiene_e2e PROPERTIES LABELS "node;slow" TIMEOUT 600)

# --- several instances on one PostgreSQL (issue 10): three `hanctl serve` on the registry_pg server
# (tests/registry/pg_server.sh), in a schema of its own (its own writer lock) ---
set_tests_properties(node_multi_instance_pg_e2e PROPERTIES LABELS "node;slow;postgres" FIXTURES_REQUIRED registry_pg
                     ENVIRONMENT "HAN_PG_STATE_DIR=${HAN_PG_STATE_DIR}")
