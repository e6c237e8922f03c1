# methods: every subfolder with a CMakeLists.txt defines a library psl_<folder> (llm, vision, planning, rl,
# psl, e2e, saycan, tamp, ...). This file links them, plus the registry in this folder, into psl_methods.
psl_add_modules(methods)

file(GLOB PSL_METHODS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psl_methods STATIC ${PSL_METHODS_SOURCES})
target_link_libraries(psl_methods PUBLIC psl_params psl_envs)
file(GLOB _method_parts RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_part ${_method_parts})
  if(TARGET psl_${_part})
    target_link_libraries(psl_methods PUBLIC psl_${_part})
  endif()
endforeach()
