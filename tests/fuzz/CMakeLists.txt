# Fuzz targets (issue 9): one LLVMFuzzerTestOneInput per parser, seed corpora in corpus/<target>/.
#  - every build: fuzz_corpus_<target> runs the kept corpus (seeds and every past finding) through the
#    target with the normal compiler (CTest, label fast), so a corpus regression fails CI;
#  - HAN_FUZZ=ON (clang): fuzz_<target> is a libFuzzer binary; run one with `scripts/fuzz.sh TARGET SECONDS`.
# Not here yet: the HTTP request path and episode JSON (they come with the server).
set(HAN_FUZZ_TARGETS motion_csv motion_json typed_data keystore abi rlp merkle_proof)
set(HAN_FUZZ_LIB_motion_csv han::validator)
set(HAN_FUZZ_LIB_motion_json han::validator)
set(HAN_FUZZ_LIB_typed_data han::eip712)
set(HAN_FUZZ_LIB_keystore han::eip712)
set(HAN_FUZZ_LIB_abi han::eip712)
set(HAN_FUZZ_LIB_rlp han::eip712)
set(HAN_FUZZ_LIB_merkle_proof han::registry)

# The libFuzzer binaries link only the parsers they drive (the motion readers need no MuJoCo, the proof
# documents no SQLite), so that the instrumented build stays small.
if(HAN_FUZZ)
  file(GLOB _motion_sources ${CMAKE_SOURCE_DIR}/validator/src/motion_*.cpp)
  add_library(han_fuzz_motion STATIC ${_motion_sources})
  target_include_directories(han_fuzz_motion PUBLIC ${CMAKE_SOURCE_DIR}/validator/include)
  target_link_libraries(han_fuzz_motion PUBLIC han::eip712 nlohmann_json::nlohmann_json)
  add_library(han_fuzz_proofs STATIC ${CMAKE_SOURCE_DIR}/registry/src/proof_document.cpp
                                     ${CMAKE_SOURCE_DIR}/registry/src/merkle_tree.cpp
                                     ${CMAKE_SOURCE_DIR}/registry/src/merkle_verify.cpp)
  target_include_directories(han_fuzz_proofs PUBLIC ${CMAKE_SOURCE_DIR}/registry/include)
  target_link_libraries(han_fuzz_proofs PUBLIC han::eip712 nlohmann_json::nlohmann_json)
  set(HAN_FUZZ_ONLY_motion_csv han_fuzz_motion)
  set(HAN_FUZZ_ONLY_motion_json han_fuzz_motion)
  set(HAN_FUZZ_ONLY_merkle_proof han_fuzz_proofs)
endif()

foreach(t IN LISTS HAN_FUZZ_TARGETS)
  if(HAN_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    if(HAN_FUZZ_ONLY_${t})
      target_link_libraries(fuzz_${t} PRIVATE ${HAN_FUZZ_ONLY_${t}})
    else()
      target_link_libraries(fuzz_${t} PRIVATE ${HAN_FUZZ_LIB_${t}})
    endif()
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
  add_executable(fuzz_corpus_${t} fuzz_${t}.cpp corpus_main.cpp)
  target_link_libraries(fuzz_corpus_${t} PRIVATE ${HAN_FUZZ_LIB_${t}})
  add_test(NAME fuzz_corpus_${t} COMMAND fuzz_corpus_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  set_tests_properties(fuzz_corpus_${t} PROPERTIES LABELS fast TIMEOUT 300)
endforeach()
