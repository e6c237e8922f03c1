# psl_plan: the Plan stage that psl and saycan share: prompts, the LLM call, parsing answers, the hallucination
# filter and grounding of labels to scene objects (README.md).
file(GLOB PSL_PLAN_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psl_plan STATIC ${PSL_PLAN_SRC})
target_link_libraries(psl_plan PUBLIC psl_harness_api psl_envs psl_llm)
