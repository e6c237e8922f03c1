# psl_e2e: the `e2e` baseline (DrQ-v2 on the global view over the whole task).
file(GLOB PSL_E2E_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psl_e2e STATIC ${PSL_E2E_SOURCES})
target_link_libraries(psl_e2e PUBLIC psl_harness_api psl_envs psl_rl psl_methods fmt::fmt)
