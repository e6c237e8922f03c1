# psl_tamp: the `tamp` baseline (symbolic pick/place/push/open/turn domain, forward search for the operator
# skeleton, samplers with backtracking, motion plans with the `sim` checker, joint-target execution).
# Shared parts come from psl_planning and psl_manipulation. Like psl_scripted it calls methods/evaluation.cc in
# psl_methods; CMake resolves the cycle.
file(GLOB PSL_TAMP_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psl_tamp STATIC ${PSL_TAMP_SRC})
target_link_libraries(psl_tamp PUBLIC psl_harness_api psl_envs psl_planning psl_manipulation psl_methods fmt::fmt)
# Development tool: per-episode traces (tools/tamp_trace.cc).
add_executable(tamp-trace ${CMAKE_CURRENT_SOURCE_DIR}/tools/tamp_trace.cc)
target_link_libraries(tamp-trace PRIVATE psl_tamp)
