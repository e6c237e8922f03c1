file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(test_tamp ${SRC})
target_link_libraries(test_tamp PRIVATE psl_tamp GTest::gtest_main)
psl_discover_tests(test_tamp)
