# psl_params: the parameter declarations every module uses (tiny, no dependencies beyond fmt).
add_library(psl_params STATIC params.cc)
target_link_libraries(psl_params PUBLIC fmt::fmt)

# psl_harness: grids, cell identity, the SQLite store, schedulers, worker, reports and CLI subcommands.
file(GLOB PSL_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM PSL_HARNESS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/params.cc ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
psl_uses_source_dir(cli_plot.cc report_paper.cc budgets.cc)
# The code version workers store with each cell, taken at build time (cmake/code_version.cmake runs every build).
set(PSL_CODE_VERSION_CC ${CMAKE_BINARY_DIR}/generated/code_version.cc)
add_custom_target(psl_code_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${PSL_CODE_VERSION_CC} -P ${CMAKE_SOURCE_DIR}/cmake/code_version.cmake
  BYPRODUCTS ${PSL_CODE_VERSION_CC} COMMENT "code version")
add_library(psl_harness STATIC ${PSL_HARNESS_SOURCES} ${PSL_CODE_VERSION_CC})
add_dependencies(psl_harness psl_code_version)
target_link_libraries(psl_harness PUBLIC psl_params psl_methods psl_envs yaml-cpp CLI11::CLI11 fmt::fmt
  SQLite::SQLite3 OpenSSL::Crypto nlohmann_json::nlohmann_json Threads::Threads)

add_executable(psl-harness main.cc)
target_link_libraries(psl-harness PRIVATE psl_harness)
set_target_properties(psl-harness PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
