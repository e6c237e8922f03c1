# test_robosuite: scenes, resets, rewards, success tests and every registered task through the Env (fast).
# test_robosuite_oracle: the scripted oracle on a few episodes (links the method libraries).
file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
list(REMOVE_ITEM SRC ${CMAKE_CURRENT_SOURCE_DIR}/oracle_test.cc)
add_executable(test_robosuite ${SRC})
target_link_libraries(test_robosuite PRIVATE psl_envs GTest::gtest_main)
psl_discover_tests(test_robosuite)

add_executable(test_robosuite_oracle oracle_test.cc)
target_link_libraries(test_robosuite_oracle PRIVATE psl_scripted GTest::gtest_main)
psl_discover_tests(test_robosuite_oracle)
