# validator: the physics gate on MuJoCo. Motions in, metrics out. No HTTP, no database.
#  - han::validator       the gate (include/: gate.h and the types it is made of; src/: the stages, the
#                         tracker, MuJoCo, inverse dynamics, resampling — internal);
#  - han::validator_zoo   the synthetic motion zoo and its fakes (zoo/): hanctl zoo/fake, eval, tests;
#  - han::validator_eval  `hanctl eval` on a folder of motions (eval/), with the zoo's fakes.
# The gateway links han::validator only.
file(GLOB HAN_VALIDATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(han_validator ${HAN_VALIDATOR_SOURCES})
add_library(han::validator ALIAS han_validator)
target_include_directories(han_validator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(han_validator
  PUBLIC han::eip712 mujoco::mujoco Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(han_validator PUBLIC HAN_ROBOTS_DIR="${CMAKE_SOURCE_DIR}/robots"
                                                HAN_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")

# The zoo builds its motions with the validator's MuJoCo wrapper (src/mujoco_env.h), hence the private
# include of src/.
file(GLOB HAN_VALIDATOR_ZOO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/zoo/src/*.cpp)
add_library(han_validator_zoo ${HAN_VALIDATOR_ZOO_SOURCES})
add_library(han::validator_zoo ALIAS han_validator_zoo)
target_include_directories(han_validator_zoo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/zoo/include
                                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(han_validator_zoo PUBLIC han::validator)

# --stage1-only runs stage 1 alone (src/stage1_result.h), hence the private include of src/.
file(GLOB HAN_VALIDATOR_EVAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/eval/src/*.cpp)
add_library(han_validator_eval ${HAN_VALIDATOR_EVAL_SOURCES})
add_library(han::validator_eval ALIAS han_validator_eval)
target_include_directories(han_validator_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/eval/include
                                              PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(han_validator_eval PUBLIC han::validator han::validator_zoo Threads::Threads)
