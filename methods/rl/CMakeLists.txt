# psl_rl: DrQ-v2 (libtorch), replay with frame stacks by index, random-shift augmentation, the off-policy
# training loop with checkpoints. Public headers are torch-free; <torch/torch.h> appears only in .cc files.
file(GLOB PSL_RL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psl_rl STATIC ${PSL_RL_SOURCES})
# psl_methods provides the shared evaluation protocol (methods/evaluation.h); static libraries may form a cycle.
target_link_libraries(psl_rl PUBLIC psl_harness_api psl_envs psl_methods fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE ${TORCH_LIBRARIES})
target_include_directories(psl_rl PRIVATE ${TORCH_INCLUDE_DIRS})
# oneDNN (Debian libdnnl-dev; libtorch already links its runtime) gives the learner's MLP GEMMs AVX-512 kernels
# regardless of OPENBLAS_CORETYPE (README.md here, "The update"). Without it the same code runs on torch's BLAS.
find_package(dnnl CONFIG QUIET)
if(dnnl_FOUND)
  target_link_libraries(psl_rl PRIVATE DNNL::dnnl)
  set_source_files_properties(drqv2_mlp.cc PROPERTIES COMPILE_DEFINITIONS PSL_HAVE_DNNL=1)
else()
  message(STATUS "psl_rl: oneDNN not found (apt-get install libdnnl-dev); the learner's GEMMs use torch's BLAS")
endif()
# The fused Adam loop vectorizes its sqrt only without errno (no other effect: the loop never sees a negative).
set_source_files_properties(drqv2_flat.cc PROPERTIES COMPILE_OPTIONS -fno-math-errno)
# The LayerNorm + ReLU row loops of the Q heads: `omp simd` reductions (no OpenMP runtime, no threads) and no
# errno on their sqrt, so they vectorize (drqv2_mlp.cc says how).
set_source_files_properties(drqv2_mlp.cc PROPERTIES COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno")
