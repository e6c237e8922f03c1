# tests/harness: the store (in process), the launcher/worker and the params goldens (spawning the real
# psl-harness binary), and the include rules of harness/README.md.
file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
psl_uses_source_dir(launcher_test.cc params_golden_test.cc shard_test.cc)
add_executable(test_harness ${SRC})
target_link_libraries(test_harness PRIVATE psl_harness GTest::gtest_main)
target_compile_definitions(test_harness PRIVATE PSL_HARNESS_BIN="$<TARGET_FILE:psl-harness>")
add_dependencies(test_harness psl-harness)
psl_discover_tests(test_harness PROPERTIES TIMEOUT 300)
# The include rules of harness/README.md, checked on the source tree.
add_test(NAME harness.include_rules COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/include_rules.sh ${CMAKE_SOURCE_DIR})
