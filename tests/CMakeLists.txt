include(GoogleTest)
if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # In a unity batch every test file is an included file, so GCC takes each TEST_F on a fixture from an
  # anonymous namespace for a header class using a file-local type (-Wsubobject-linkage): not so here.
  add_compile_options(-Wno-subobject-linkage)
endif()
set(HAN_REFERENCE_DIR ${HAN_SHARED_DIR}/reference)

# han_add_gtest(NAME SOURCES... LIBS ... LABELS ...): one gtest executable, its cases registered with CTest.
function(han_add_gtest name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/common)
  target_compile_definitions(${name} PRIVATE HAN_REFERENCE_DIR="${HAN_REFERENCE_DIR}"
                                             HAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  if(NOT T_LABELS)
    set(T_LABELS fast)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                                  ENVIRONMENT "HAN_G1_REFERENCE=${HAN_REFERENCE_DIR}/unitree_g1/g1.xml")
endfunction()

add_subdirectory(eip712)
add_subdirectory(registry)
add_subdirectory(validator)
add_subdirectory(gateway)
add_subdirectory(node)
add_subdirectory(chain)
add_subdirectory(fuzz)
