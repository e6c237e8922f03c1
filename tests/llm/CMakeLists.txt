file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(test_llm ${SRC})
target_link_libraries(test_llm PRIVATE psl_plan psl_llm GTest::gtest_main)
psl_discover_tests(test_llm)
