# psl_random: the `random` method (uniform random actions, evaluated with the shared protocol).
# It calls methods/evaluation.cc, which lives in psl_methods; the two static libraries form a link cycle that
# CMake resolves by repeating them on the link line.
add_library(psl_random STATIC random_method.cc)
target_link_libraries(psl_random PUBLIC psl_harness_api psl_envs psl_methods fmt::fmt)
