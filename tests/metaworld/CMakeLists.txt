# test_metaworld: reward pieces, goals, success tests at hand-set states, the Env on every MW task, bad input (fast).
# test_metaworld_oracle: the scripted oracle on a few eval episodes per task (links the method libraries).
add_executable(test_metaworld metaworld_test.cc)
target_link_libraries(test_metaworld PRIVATE psl_envs GTest::gtest_main)
psl_discover_tests(test_metaworld)

add_executable(test_metaworld_oracle oracle_test.cc)
target_link_libraries(test_metaworld_oracle PRIVATE psl_scripted GTest::gtest_main)
psl_discover_tests(test_metaworld_oracle)

# test_metaworld_grid: MW task names in grids against the real registries (links the harness).
psl_uses_source_dir(grid_test.cc)
add_executable(test_metaworld_grid grid_test.cc)
target_link_libraries(test_metaworld_grid PRIVATE psl_harness GTest::gtest_main)
psl_discover_tests(test_metaworld_grid)
