file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
psl_uses_source_dir(results_cli_test.cc video_test.cc)
add_executable(test_report ${SRC})
target_link_libraries(test_report PRIVATE psl_harness GTest::gtest_main SQLite::SQLite3)
# results_cli_test.cc runs the real binary (export, import, table, status, plot).
target_compile_definitions(test_report PRIVATE PSL_HARNESS_BIN="$<TARGET_FILE:psl-harness>")
add_dependencies(test_report psl-harness)
psl_discover_tests(test_report PROPERTIES TIMEOUT 600)
