# psl_raps: the `raps` baseline (primitive libraries, their executor, the RAPS env wrapper over DrQ-v2).
file(GLOB PSL_RAPS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psl_raps STATIC ${PSL_RAPS_SOURCES})
target_link_libraries(psl_raps PUBLIC psl_harness_api psl_envs psl_rl psl_manipulation psl_methods fmt::fmt)
