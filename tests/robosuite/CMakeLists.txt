file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(test_robosuite ${SRC})
target_link_libraries(test_robosuite PRIVATE psl_envs GTest::gtest_main)
gtest_discover_tests(test_robosuite DISCOVERY_MODE PRE_TEST)
