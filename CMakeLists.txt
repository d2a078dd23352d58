cmake_minimum_required(VERSION 3.25)
project(Parley VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Speech-driven 3D face animation with composite and regional facial movements"
        HOMEPAGE_URL "https://parley.invalid")

option(PARLEY_WITH_GUI "Build the Qt 6 widgets library and the parley GUI" ON)
option(PARLEY_WITH_TESTS "Build the test suites" ON)
option(PARLEY_FUZZ "Build only the libFuzzer targets of the parsers (tests/fuzz; clang, see the fuzz preset)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ParleyWarnings)
include(GNUInstallDirs)

set(PARLEY_RESOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/resources)

# The fuzz build compiles the parsers' own sources and nothing else (no libtorch, no Qt), so it
# stays small enough for CI.
if(PARLEY_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(core)
add_subdirectory(app/cli)
if(PARLEY_WITH_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/widgets/CMakeLists.txt)
  add_subdirectory(widgets)
  add_subdirectory(app/gui)
endif()
if(PARLEY_WITH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/packaging/CMakeLists.txt)
  add_subdirectory(packaging)
endif()
