# validator: the physics gate on MuJoCo. Motions in, metrics out. No HTTP, no database.
file(GLOB HAN_VALIDATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(han_validator ${HAN_VALIDATOR_SOURCES})
add_library(han::validator ALIAS han_validator)
target_include_directories(han_validator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(han_validator
  PUBLIC han::eip712 mujoco::mujoco Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(han_validator PUBLIC HAN_ROBOTS_DIR="${CMAKE_SOURCE_DIR}/robots"
                                                HAN_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
