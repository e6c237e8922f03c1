# tests/raps: the primitive library, the flat action, the executor and env wrapper on the real robosuite tasks, the
# scripted primitive sequences (RS-Lift, RS-Can) and the grid-load check (with the psl-harness binary for exit 2).
file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(test_raps ${SRC})
target_link_libraries(test_raps PRIVATE psl_raps psl_harness GTest::gtest_main)
target_compile_definitions(test_raps PRIVATE PSL_HARNESS_BIN="$<TARGET_FILE:psl-harness>")
add_dependencies(test_raps psl-harness)
psl_discover_tests(test_raps PROPERTIES TIMEOUT 600)
