# psl_harness_api: what envs/ and methods/ may use of the harness (api/: parameter declarations, the Recorder,
# UsageError). Tiny, and nothing beyond fmt.
add_library(psl_harness_api STATIC api/params.cc)
target_link_libraries(psl_harness_api PUBLIC fmt::fmt)

# psl_harness: grids, cell identity, the SQLite store, the scheduler and worker, reports, the CLI subcommands and
# the benches (see README.md in this folder for what each subfolder holds).
file(GLOB PSL_HARNESS_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/grid/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/store/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/run/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cc)
list(REMOVE_ITEM PSL_HARNESS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cc)
psl_uses_source_dir(cli/plot.cc report/paper.cc grid/budgets.cc bench/learn.cc)
# The code version workers store with each cell, taken at build time (cmake/code_version.cmake runs every build).
set(PSL_CODE_VERSION_CC ${CMAKE_BINARY_DIR}/generated/code_version.cc)
add_custom_target(psl_code_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${PSL_CODE_VERSION_CC} -P ${CMAKE_SOURCE_DIR}/cmake/code_version.cmake
  BYPRODUCTS ${PSL_CODE_VERSION_CC} COMMENT "code version")
add_library(psl_harness STATIC ${PSL_HARNESS_SOURCES} ${PSL_CODE_VERSION_CC})
add_dependencies(psl_harness psl_code_version)
target_link_libraries(psl_harness PUBLIC psl_harness_api psl_methods psl_envs yaml-cpp CLI11::CLI11 fmt::fmt
  SQLite::SQLite3 OpenSSL::Crypto nlohmann_json::nlohmann_json Threads::Threads)

add_executable(psl-harness cli/main.cc)
target_link_libraries(psl-harness PRIVATE psl_harness)
set_target_properties(psl-harness PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
