# psl_learn: the `psl` method (learn_*.cc + method_*.cc): the plan (the shared Plan stage, psl_plan), the
# Sequencing Module (the shared psl_seq, methods/seq) and one DrQ-v2 policy across stages (psl_rl).
file(GLOB PSL_LEARN_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/learn_*.cc ${CMAKE_CURRENT_SOURCE_DIR}/method_*.cc)
add_library(psl_learn STATIC ${PSL_LEARN_SRC})
target_link_libraries(psl_learn PUBLIC psl_harness_api psl_envs psl_seq psl_plan psl_llm psl_rl fmt::fmt)
