# Tests for eip712/ (see tests/CMakeLists.txt for han_add_gtest).
han_add_gtest(eip712_core_tests SOURCES test_core.cpp LIBS han::eip712)
