# psl_scripted: the `scripted` oracle (privileged-state pick/place/door scripts through the OSC), evaluated with
# the shared protocol. Like psl_random it calls methods/evaluation.cc in psl_methods; CMake resolves the cycle.
file(GLOB PSL_SCRIPTED_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psl_scripted STATIC ${PSL_SCRIPTED_SRC})
target_link_libraries(psl_scripted PUBLIC psl_harness_api psl_envs psl_manipulation psl_methods fmt::fmt)

# oracle_trace: diagnostic driver (per-episode outcomes and per-step traces of the oracle on the eval seeds).
add_executable(oracle_trace ${CMAKE_CURRENT_SOURCE_DIR}/tools/oracle_trace.cc)
target_link_libraries(oracle_trace PRIVATE psl_scripted)
