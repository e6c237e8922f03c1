file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(test_vision ${SRC})
target_link_libraries(test_vision PRIVATE psl_vision GTest::gtest_main)
psl_discover_tests(test_vision)
# point_index_test.cc compares with PCL's own k-d tree and outlier removal.
target_include_directories(test_vision PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(test_vision PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(test_vision PRIVATE ${PCL_LIBRARIES})
