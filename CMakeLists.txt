cmake_minimum_required(VERSION 3.25)
project(han_oracle_gateway VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(HAN_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(HAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HAN_BUILD_BENCH "Build the bench/ programs" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(HAN_WERROR)
  add_compile_options(-Werror)
endif()
option(HAN_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; implies ASan + UBSan)" OFF)
if(HAN_FUZZ)
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
option(HAN_SANITIZE_THREAD "Build with ThreadSanitizer (the concurrency tests; not with HAN_SANITIZE)" OFF)
if(HAN_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(HAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# GCC documents that -fsanitize makes -Wmaybe-uninitialized report false positives (here: inside <regex> and
# <functional> in a unity build at -O1); the normal build keeps the warning as an error.
if((HAN_SANITIZE OR HAN_SANITIZE_THREAD) AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-maybe-uninitialized)
endif()

# han_compiles_asio(TARGET): for the targets whose sources include Boost.Asio (the HTTP server, the chain
# client's HTTP, the tests' HTTP client). GCC 12 warns under -fsanitize=thread (-Wtsan, an error with
# -Werror) that ThreadSanitizer does not model std::atomic_thread_fence, which Asio's scheduler calls
# (executor_op.hpp); TSan then sees that fence's ordering as none at all, which could only show a race
# that is not there, never hide one. Off for these targets only, so a fence in our own code still fails.
function(han_compiles_asio target)
  if(HAN_SANITIZE_THREAD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-tsan)
  endif()
endfunction()

find_package(PkgConfig REQUIRED)
pkg_check_modules(SECP256K1 REQUIRED IMPORTED_TARGET libsecp256k1)
pkg_check_modules(CRYPTOPP REQUIRED IMPORTED_TARGET libcrypto++)
pkg_check_modules(PQXX REQUIRED IMPORTED_TARGET libpqxx)  # the registry's PostgreSQL backend
find_package(OpenSSL REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
# Debian's mujocoConfig names /usr/include/libqhull_r/ even when libqhull-dev is absent; keep only real paths.
get_target_property(_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _mj_inc EXCLUDE REGEX "libqhull_r")
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mj_inc}")
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)

enable_testing()

# Paths the tests and tools read at run time.
set(HAN_SOURCE_DIR ${CMAKE_SOURCE_DIR})
set(HAN_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared CACHE PATH "Folder with reference/ (SPEC vectors, G1 reference model)")

add_subdirectory(eip712)
add_subdirectory(validator)
add_subdirectory(registry)
add_subdirectory(gateway)
add_subdirectory(tests)
if(HAN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
