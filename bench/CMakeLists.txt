# One executable per bench_*.cpp; run them by hand (see README), never from CTest.
file(GLOB HAN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${HAN_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE han::eip712 han::validator han::registry han::gateway benchmark::benchmark
                                        PkgConfig::SECP256K1)
  target_compile_definitions(${name} PRIVATE HAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()

# bench_gateway drives the real HTTP server (g-http): the gateway libraries and the test HTTP client.
target_link_libraries(bench_gateway PRIVATE han::gateway han::gateway_http Boost::headers)
target_include_directories(bench_gateway PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)

# bench_validator runs the zoo's motions and `hanctl eval`'s runner, and replays a gate run's MuJoCo inputs
# through stage 2's internal record (validator/src/stage2_run.h).
target_link_libraries(bench_validator PRIVATE han::validator_zoo han::validator_eval)
target_include_directories(bench_validator PRIVATE ${CMAKE_SOURCE_DIR}/validator/src)
