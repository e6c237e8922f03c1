file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(test_envs_core ${SRC})
target_link_libraries(test_envs_core PRIVATE psl_envs GTest::gtest_main)
gtest_discover_tests(test_envs_core DISCOVERY_MODE PRE_TEST)
