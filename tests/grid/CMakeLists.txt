file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(test_grid ${SRC})
target_link_libraries(test_grid PRIVATE psl_harness GTest::gtest_main)
gtest_discover_tests(test_grid DISCOVERY_MODE PRE_TEST)
