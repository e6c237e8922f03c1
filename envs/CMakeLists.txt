# envs: MuJoCo tasks and robots; knows nothing of methods or the harness.
file(GLOB PSL_ENVS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/robosuite/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/metaworld/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psl_envs STATIC ${PSL_ENVS_SOURCES})
target_link_libraries(psl_envs PUBLIC mujoco::mujoco PkgConfig::OSMESA Eigen3::Eigen fmt::fmt
  ${OpenCV_LIBS})
target_include_directories(psl_envs PUBLIC ${OpenCV_INCLUDE_DIRS})
