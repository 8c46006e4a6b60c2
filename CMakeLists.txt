# mend: MEND (Srinivas 1977) error recovery in a MuJoCo model of the JPL breadboard robot.
cmake_minimum_required(VERSION 3.25)
project(mend VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(MEND_GL_BACKEND "OSMESA" CACHE STRING "Off-screen GL backend: OSMESA or EGL (surfaceless)")
set_property(CACHE MEND_GL_BACKEND PROPERTY STRINGS OSMESA EGL)
option(MEND_BUILD_TESTS "Build the GoogleTest suites" ON)
option(MEND_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MEND_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; a build directory of its own)"
       OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 warns falsely on `"literal" + std::string` at -O2/-O3 (GCC bug 105329)
  add_compile_options(-Wno-restrict)
endif()

include(cmake/Dependencies.cmake)

if(MEND_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "mend: MEND_FUZZ needs clang (CC=clang CXX=clang++), not "
                        "${CMAKE_CXX_COMPILER_ID}")
  endif()
  # every library of this build is instrumented for the fuzzers and checked by ASan and UBSan
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# where the binary finds mjcf/ and core/knowledge/ when no flag or MEND_DATA_DIR says otherwise
set(MEND_SOURCE_DATA_DIR "${CMAKE_SOURCE_DIR}")
set(MEND_INSTALL_DATA_DIR "${CMAKE_INSTALL_PREFIX}/share/mend")

add_subdirectory(core)
add_subdirectory(recovery)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(tools)

if(MEND_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MEND_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MEND_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()

install(DIRECTORY mjcf DESTINATION share/mend)
install(DIRECTORY core/knowledge DESTINATION share/mend/core)
