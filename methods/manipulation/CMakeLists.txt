# psl_manipulation: parts several manipulation methods share (grasp specs, pose-control math, arm state). Only
# envs and the planning library's types below it; no method folder.
file(GLOB PSL_MANIPULATION_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psl_manipulation STATIC ${PSL_MANIPULATION_SRC})
target_link_libraries(psl_manipulation PUBLIC psl_envs psl_planning fmt::fmt)
