file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(test_seq ${SRC})
target_link_libraries(test_seq PRIVATE psl_seq GTest::gtest_main)
psl_discover_tests(test_seq)
