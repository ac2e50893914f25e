# Fuzz targets (issue 9): one LLVMFuzzerTestOneInput per parser, seed corpora in corpus/<target>/.
#  - every build: fuzz_corpus_<target> runs the kept corpus (seeds and every past finding) through the
#    target with the normal compiler (CTest, label fast), so a corpus regression fails CI;
#  - HAN_FUZZ=ON (clang): fuzz_<target> is a libFuzzer binary; run one with `scripts/fuzz.sh TARGET SECONDS`.
set(HAN_FUZZ_TARGETS motion_csv motion_json typed_data keystore abi rlp merkle_proof http episode)
set(HAN_FUZZ_LIB_motion_csv han::validator)
set(HAN_FUZZ_LIB_motion_json han::validator)
set(HAN_FUZZ_LIB_typed_data han::eip712)
set(HAN_FUZZ_LIB_keystore han::eip712)
set(HAN_FUZZ_LIB_abi han::eip712)
set(HAN_FUZZ_LIB_rlp han::eip712)
set(HAN_FUZZ_LIB_merkle_proof han::registry)
set(HAN_FUZZ_LIB_http han::gateway_http Boost::headers)  # drives gateway/src/http/core.h (internal)
set(HAN_FUZZ_LIB_episode han::gateway)                   # drives gateway/src/episode_request.h (internal)
set(HAN_FUZZ_INCLUDE_http ${CMAKE_SOURCE_DIR}/gateway/src/http)
set(HAN_FUZZ_INCLUDE_episode ${CMAKE_SOURCE_DIR}/gateway/src)

# The libFuzzer binaries link only the parsers they drive (the motion readers need no MuJoCo, the proof
# documents no SQLite), so that the instrumented build stays small.
if(HAN_FUZZ)
  file(GLOB _motion_sources ${CMAKE_SOURCE_DIR}/validator/src/motion_*.cpp)
  add_library(han_fuzz_motion STATIC ${_motion_sources})
  target_include_directories(han_fuzz_motion PUBLIC ${CMAKE_SOURCE_DIR}/validator/include)
  target_link_libraries(han_fuzz_motion PUBLIC han::eip712 nlohmann_json::nlohmann_json)
  add_library(han_fuzz_proofs STATIC ${CMAKE_SOURCE_DIR}/registry/src/proof_document.cpp
                                     ${CMAKE_SOURCE_DIR}/registry/src/merkle_tree.cpp
                                     ${CMAKE_SOURCE_DIR}/registry/src/merkle_verify.cpp
                                     ${CMAKE_SOURCE_DIR}/registry/src/quorum.cpp)
  target_include_directories(han_fuzz_proofs PUBLIC ${CMAKE_SOURCE_DIR}/registry/include)
  target_link_libraries(han_fuzz_proofs PUBLIC han::eip712 nlohmann_json::nlohmann_json)
  set(HAN_FUZZ_ONLY_motion_csv han_fuzz_motion)
  set(HAN_FUZZ_ONLY_motion_json han_fuzz_motion)
  set(HAN_FUZZ_ONLY_merkle_proof han_fuzz_proofs)
endif()

function(han_fuzz_internals exe t)
  if(HAN_FUZZ_INCLUDE_${t})
    target_include_directories(${exe} PRIVATE ${HAN_FUZZ_INCLUDE_${t}})
  endif()
  target_compile_definitions(${exe} PRIVATE HAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endfunction()

foreach(t IN LISTS HAN_FUZZ_TARGETS)
  if(HAN_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    han_fuzz_internals(fuzz_${t} ${t})
    if(HAN_FUZZ_ONLY_${t})
      target_link_libraries(fuzz_${t} PRIVATE ${HAN_FUZZ_ONLY_${t}})
    else()
      target_link_libraries(fuzz_${t} PRIVATE ${HAN_FUZZ_LIB_${t}})
    endif()
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
  add_executable(fuzz_corpus_${t} fuzz_${t}.cpp corpus_main.cpp)
  han_fuzz_internals(fuzz_corpus_${t} ${t})
  target_link_libraries(fuzz_corpus_${t} PRIVATE ${HAN_FUZZ_LIB_${t}})
  add_test(NAME fuzz_corpus_${t} COMMAND fuzz_corpus_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  set_tests_properties(fuzz_corpus_${t} PROPERTIES LABELS fast TIMEOUT 300)
endforeach()
