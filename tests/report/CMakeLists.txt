file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(test_report ${SRC})
target_link_libraries(test_report PRIVATE psl_harness GTest::gtest_main SQLite::SQLite3)
gtest_discover_tests(test_report DISCOVERY_MODE PRE_TEST)
