file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(test_saycan ${SRC})
target_link_libraries(test_saycan PRIVATE psl_saycan psl_methods GTest::gtest_main)
psl_discover_tests(test_saycan)
