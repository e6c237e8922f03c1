cmake_minimum_required(VERSION 3.22)
project(psl_harness LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Dependencies (Debian 12 packages, installed by `make deps`).
find_package(mujoco 2.2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(nlohmann_json 3 REQUIRED)
find_package(ompl REQUIRED)
find_package(nanoflann REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common filters kdtree)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(Torch REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# PSL_SANITIZE=address (or undefined, or address,undefined): a sanitizer build for hunting memory errors, e.g.
# `cmake -S . -B build-asan -DPSL_SANITIZE=address && cmake --build build-asan --target test_rl` (methods/rl/README.md).
set(PSL_SANITIZE "" CACHE STRING "sanitizers to build with (-fsanitize=...), empty for none")
if(PSL_SANITIZE)
  add_compile_options(-fsanitize=${PSL_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${PSL_SANITIZE})
endif()

# The source tree root is the include root: #include "envs/env.h", "harness/api/params.h", ...
include_directories(${CMAKE_SOURCE_DIR})
# PSL_SOURCE_DIR (where experiments/, prompts/, results/paper live) is defined only for the files that read it, so
# every other object file is the same in any clone and ccache (CCACHE_BASEDIR) shares it between checkouts.
function(psl_uses_source_dir)
  set_source_files_properties(${ARGN} PROPERTIES COMPILE_DEFINITIONS PSL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endfunction()

# Every module folder with a CMakeLists.txt is added; each defines its own library.
macro(psl_add_modules parent)
  file(GLOB _children RELATIVE ${CMAKE_SOURCE_DIR}/${parent} ${CMAKE_SOURCE_DIR}/${parent}/*)
  list(SORT _children)
  foreach(_child ${_children})
    if(EXISTS ${CMAKE_SOURCE_DIR}/${parent}/${_child}/CMakeLists.txt)
      add_subdirectory(${parent}/${_child})
    endif()
  endforeach()
endmacro()

add_subdirectory(envs)
add_subdirectory(methods)
add_subdirectory(harness)

enable_testing()
include(GoogleTest)
# Every test binary registers through psl_discover_tests(TARGET [gtest_discover_tests options...]): discovery runs
# the binary with --gtest_list_tests when ctest starts, and on a loaded 2-core machine CMake's default 5 s limit
# is not enough (binaries link MuJoCo, torch and OMPL; ctest then aborts the whole run). CMake 3.25 has no
# variable for that limit, hence the function.
function(psl_discover_tests target)
  gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 120 ${ARGN})
endfunction()
psl_add_modules(tests)
