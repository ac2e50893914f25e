# Tests for validator/ (see tests/CMakeLists.txt for han_add_gtest).
