# Tests for registry/ (see tests/CMakeLists.txt for han_add_gtest).
han_add_gtest(registry_merkle_tests SOURCES test_merkle_vectors.cpp test_merkle_property.cpp
              LIBS han::registry nlohmann_json::nlohmann_json)
han_add_gtest(registry_store_tests SOURCES test_registry_log.cpp test_vehan.cpp test_credits.cpp
              test_devices_keys_claims.cpp test_integrity.cpp test_concurrency.cpp test_read_only.cpp
              LIBS han::registry SQLite::SQLite3)

# The crash test drives a separate writer process that it kills with SIGKILL.
add_executable(registry_crash_child crash_child.cpp)
target_link_libraries(registry_crash_child PRIVATE han::registry)
han_add_gtest(registry_crash_tests SOURCES test_crash.cpp LIBS han::registry TIMEOUT 300)
target_compile_definitions(registry_crash_tests PRIVATE HAN_CRASH_CHILD="$<TARGET_FILE:registry_crash_child>")
add_dependencies(registry_crash_tests registry_crash_child)

# hanctl log/db subcommands, driven through the real binary.
if(TARGET hanctl)
  han_add_gtest(registry_cli_tests SOURCES test_cli_log.cpp LIBS han::registry SQLite::SQLite3 nlohmann_json::nlohmann_json)
  target_compile_definitions(registry_cli_tests PRIVATE HAN_HANCTL="$<TARGET_FILE:hanctl>")
  add_dependencies(registry_cli_tests hanctl)
endif()
