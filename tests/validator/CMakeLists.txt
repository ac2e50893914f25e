# Tests for validator/ (see tests/CMakeLists.txt for han_add_gtest).
han_add_gtest(test_robot_profile SOURCES test_robot_profile.cpp LIBS han::validator LABELS fast)
han_add_gtest(test_robot_fidelity SOURCES test_robot_fidelity.cpp LIBS han::validator LABELS fast)
han_add_gtest(test_robot_stand SOURCES test_robot_stand.cpp LIBS han::validator LABELS fast)
han_add_gtest(validator_motion_io_tests SOURCES test_motion_io.cpp LIBS han::validator)
han_add_gtest(validator_motion_resample_tests SOURCES test_motion_resample.cpp LIBS han::validator)
han_add_gtest(validator_nnls_tests SOURCES test_nnls.cpp LIBS han::validator)
han_add_gtest(validator_stage1_tests SOURCES test_stage1.cpp LIBS han::validator)
han_add_gtest(test_zoo SOURCES test_zoo.cpp LIBS han::validator LABELS fast)
