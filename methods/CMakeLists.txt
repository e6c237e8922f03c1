# methods: shared parts (llm, vision, planning, rl, manipulation, plan, seq) and one folder per method, each
# defining its own library. A method includes shared parts only, never another method's folder.
# Order matters only for if(TARGET ...) checks inside the subfolders: shared parts come first.
foreach(_part llm vision planning rl manipulation plan seq)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_part}/CMakeLists.txt)
    add_subdirectory(${_part})
  endif()
endforeach()
file(GLOB _children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _children)
list(REMOVE_ITEM _children llm vision planning rl manipulation plan seq)
foreach(_child ${_children})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_child}/CMakeLists.txt)
    add_subdirectory(${_child})
  endif()
endforeach()

# psl_methods: the registry (registry.cc) and the shared evaluation protocol, linked with every method library.
file(GLOB PSL_METHODS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psl_methods STATIC ${PSL_METHODS_SOURCES})
target_link_libraries(psl_methods PUBLIC psl_harness_api psl_envs)
foreach(_lib psl_llm psl_vision psl_planning psl_rl psl_manipulation psl_plan psl_seq psl_learn
             psl_random psl_scripted psl_e2e psl_saycan psl_tamp)
  if(TARGET ${_lib})
    target_link_libraries(psl_methods PUBLIC ${_lib})
  endif()
endforeach()
