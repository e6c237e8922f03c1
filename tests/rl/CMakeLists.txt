file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(test_rl ${SRC})
target_link_libraries(test_rl PRIVATE psl_rl psl_methods GTest::gtest_main)
psl_discover_tests(test_rl)
# drqv2_reference_test.cc holds a plain libtorch DrQ-v2 update to check the learner against.
target_link_libraries(test_rl PRIVATE ${TORCH_LIBRARIES})
target_include_directories(test_rl PRIVATE ${TORCH_INCLUDE_DIRS})
