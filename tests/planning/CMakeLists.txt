file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(test_planning ${SRC})
target_link_libraries(test_planning PRIVATE psl_planning GTest::gtest_main)
psl_discover_tests(test_planning)
