# Tests for eip712/ (see tests/CMakeLists.txt for han_add_gtest).
han_add_gtest(eip712_core_tests SOURCES test_core.cpp LIBS han::eip712)
han_add_gtest(eip712_typed_data_tests SOURCES test_vectors.cpp test_typed_data.cpp test_oracle_types.cpp
              test_keystore.cpp test_abi.cpp test_rlp_tx.cpp
              test_json_strict.cpp
              LIBS han::eip712)
