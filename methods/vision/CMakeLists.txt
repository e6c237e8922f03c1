# psl_vision: segmentation-mask cleanup (OpenCV), depth back-projection and point-cloud filtering (PCL),
# object position estimates and the pose-noise layer. Headers expose only Eigen and envs/env.h types (header
# only: no link to psl_envs, so this library builds and tests without the simulator).
file(GLOB PSL_VISION_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psl_vision STATIC ${PSL_VISION_SRC})
target_include_directories(psl_vision PRIVATE ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(psl_vision PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(psl_vision PUBLIC Eigen3::Eigen fmt::fmt PRIVATE ${PCL_LIBRARIES} ${OpenCV_LIBS} nanoflann::nanoflann)
