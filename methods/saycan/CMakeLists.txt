# psl_saycan: the `saycan` baseline (paper Sec. 4.2, App. E.4): the SayCan skill plan (psl_plan), the
# Sequencer to each skill's target (psl_seq) and scripted pick/place primitives (psl_manipulation's pose
# control) instead of a learned policy.
file(GLOB PSL_SAYCAN_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psl_saycan STATIC ${PSL_SAYCAN_SRC})
target_link_libraries(psl_saycan PUBLIC psl_harness_api psl_envs psl_plan psl_seq psl_manipulation psl_methods fmt::fmt)
