# Tests for registry/ (see tests/CMakeLists.txt for han_add_gtest).
