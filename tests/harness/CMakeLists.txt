# tests/harness: the store (in process) and the launcher/worker (spawning the real psl-harness binary).
file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
psl_uses_source_dir(launcher_test.cc)
add_executable(test_harness ${SRC})
target_link_libraries(test_harness PRIVATE psl_harness GTest::gtest_main)
target_compile_definitions(test_harness PRIVATE PSL_HARNESS_BIN="$<TARGET_FILE:psl-harness>")
add_dependencies(test_harness psl-harness)
gtest_discover_tests(test_harness DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 300)
