# psl_seq: the Sequencing Module (README.md): target poses, the IK options, motion planning glue, stage
# termination and the Sequencer, with its seq.* parameters. Shared by psl (methods/psl) and saycan.
file(GLOB PSL_SEQ_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psl_seq STATIC ${PSL_SEQ_SRC})
target_link_libraries(psl_seq PUBLIC psl_harness_api psl_envs psl_vision psl_planning psl_manipulation fmt::fmt)
