# Tests for gateway/ (see tests/CMakeLists.txt for han_add_gtest).
