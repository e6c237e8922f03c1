file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(test_vision ${SRC})
target_link_libraries(test_vision PRIVATE psl_vision GTest::gtest_main)
psl_discover_tests(test_vision)
