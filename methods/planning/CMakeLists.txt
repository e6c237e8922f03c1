# psl_planning: joint-space motion planning with OMPL (AIT*, RRTConnect) and collision checkers
# (robot link spheres vs a k-d tree of a scene cloud, vision::PointIndex; MuJoCo collision on a scratch mjData).
file(GLOB PSL_PLANNING_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psl_planning STATIC ${PSL_PLANNING_SRC})
target_include_directories(psl_planning PRIVATE ${OMPL_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})
target_compile_definitions(psl_planning PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(psl_planning PUBLIC psl_harness_api mujoco::mujoco Eigen3::Eigen fmt::fmt
  PRIVATE psl_vision ${OMPL_LIBRARIES} ${PCL_LIBRARIES})
