# Tests for registry/ (see tests/CMakeLists.txt for han_add_gtest).
han_add_gtest(registry_merkle_tests SOURCES test_merkle_vectors.cpp test_merkle_property.cpp
              LIBS han::registry nlohmann_json::nlohmann_json)
# The store, crash and CLI tests run twice: on SQLite files and on the PostgreSQL server that the
# registry_pg fixture starts (pg_server.sh; the tests fail, never skip, when it cannot start).
set(HAN_PG_STATE_DIR ${CMAKE_CURRENT_BINARY_DIR}/pg)
set(HAN_PG_STATE_DIR ${HAN_PG_STATE_DIR} PARENT_SCOPE)  # tests/node's multi-instance test uses the same server
add_test(NAME registry_pg_start COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pg_server.sh start ${HAN_PG_STATE_DIR})
add_test(NAME registry_pg_stop COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pg_server.sh stop ${HAN_PG_STATE_DIR})
set_tests_properties(registry_pg_start PROPERTIES FIXTURES_SETUP registry_pg LABELS "fast;postgres" TIMEOUT 120)
set_tests_properties(registry_pg_stop PROPERTIES FIXTURES_CLEANUP registry_pg LABELS "fast;postgres" TIMEOUT 60)

# han_add_both_backends(TARGET [TIMEOUT s] [LABELS …]): TARGET's cases once per backend (PG ones prefixed pg.).
function(han_add_both_backends target)
  cmake_parse_arguments(B "" "TIMEOUT" "LABELS" ${ARGN})
  if(NOT B_TIMEOUT)
    set(B_TIMEOUT 600)
  endif()
  if(NOT B_LABELS)
    set(B_LABELS fast)
  endif()
  # Each test's registry is its own schema with its own advisory writer lock: they run in parallel.
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_PREFIX pg. TEST_LIST ${target}_pg_cases
                       PROPERTIES TIMEOUT ${B_TIMEOUT} FIXTURES_REQUIRED registry_pg
                                  ENVIRONMENT "HAN_PG_STATE_DIR=${HAN_PG_STATE_DIR}")
  # gtest_discover_tests writes each element of a list-valued property as its own argument, so "fast;postgres"
  # there would be read as the label fast and a property named postgres. The labels are set instead by a
  # CTest script run after the discovered cases are loaded, on the names it lists in ${target}_pg_cases, so
  # that `ctest -L postgres` selects every case that needs the server.
  set(labels_script ${CMAKE_CURRENT_BINARY_DIR}/${target}_pg_labels.cmake)
  file(WRITE ${labels_script} "if(${target}_pg_cases)\n"
             "  set_tests_properties(\${${target}_pg_cases} PROPERTIES LABELS \"${B_LABELS};postgres\")\n"
             "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_script})
endfunction()

han_add_gtest(registry_store_tests SOURCES test_registry_log.cpp test_vehan.cpp test_credits.cpp
              test_devices_keys_claims.cpp test_integrity.cpp test_concurrency.cpp
              LIBS han::registry SQLite::SQLite3 PkgConfig::PQXX)
han_add_both_backends(registry_store_tests)
# Read-only folders and WAL files: SQLite's file format only.
han_add_gtest(registry_file_tests SOURCES test_read_only.cpp LIBS han::registry SQLite::SQLite3 PkgConfig::PQXX)

# The crash test drives a separate writer process that it kills with SIGKILL.
add_executable(registry_crash_child crash_child.cpp)
target_link_libraries(registry_crash_child PRIVATE han::registry)
han_add_gtest(registry_crash_tests SOURCES test_crash.cpp LIBS han::registry SQLite::SQLite3 PkgConfig::PQXX TIMEOUT 300)
han_add_both_backends(registry_crash_tests TIMEOUT 300)
han_add_gtest(registry_multi_writer_tests SOURCES test_multi_writer.cpp LIBS han::registry SQLite::SQLite3 PkgConfig::PQXX
              TIMEOUT 300)
target_compile_definitions(registry_multi_writer_tests PRIVATE HAN_CRASH_CHILD="$<TARGET_FILE:registry_crash_child>")
add_dependencies(registry_multi_writer_tests registry_crash_child)
han_add_both_backends(registry_multi_writer_tests TIMEOUT 300)
target_compile_definitions(registry_crash_tests PRIVATE HAN_CRASH_CHILD="$<TARGET_FILE:registry_crash_child>")
add_dependencies(registry_crash_tests registry_crash_child)

# hanctl log/db subcommands, driven through the real binary.
if(TARGET hanctl)
  han_add_gtest(registry_cli_tests SOURCES test_cli_log.cpp
                LIBS han::registry SQLite::SQLite3 PkgConfig::PQXX nlohmann_json::nlohmann_json)
  han_add_both_backends(registry_cli_tests)
  target_compile_definitions(registry_cli_tests PRIVATE HAN_HANCTL="$<TARGET_FILE:hanctl>")
  add_dependencies(registry_cli_tests hanctl)
endif()
