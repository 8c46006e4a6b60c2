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
option(MEND_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; implies MEND_SANITIZE=ON)" OFF)
# ON: every target, the test suite included, with AddressSanitizer and UndefinedBehaviorSanitizer
# (clang preferred; gcc works). thread: ThreadSanitizer instead (not with MEND_FUZZ). A build
# directory of its own: tools/setup.sh --sanitize makes build-san (ON, with MEND_FUZZ).
set(MEND_SANITIZE OFF CACHE STRING "Sanitize the whole build: OFF, ON (address+undefined), thread")
set_property(CACHE MEND_SANITIZE PROPERTY STRINGS OFF ON thread)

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
  if(MEND_SANITIZE STREQUAL "thread")
    message(FATAL_ERROR "mend: MEND_FUZZ uses ASan and UBSan; it cannot go with "
                        "MEND_SANITIZE=thread")
  endif()
  # every library of this build is instrumented for the fuzzers (coverage only: the programs
  # and test binaries link no libFuzzer, only the fuzz targets do)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
set(_mend_sanitizers "")
if(MEND_SANITIZE STREQUAL "thread")
  set(_mend_sanitizers -fsanitize=thread)
elseif(MEND_SANITIZE OR MEND_FUZZ)
  set(_mend_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()
if(_mend_sanitizers)
  # -O1 (after the build type's -O3) and line tables only: readable stacks at a bearable cost.
  # Third-party libraries (MuJoCo, OpenCV, Mesa) stay uninstrumented; the suppressions for
  # them (tools/sanitizer/) are compiled into every program, below.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(_mend_debug_info -gline-tables-only)
  else()
    set(_mend_debug_info -g1)
  endif()
  add_compile_options(${_mend_sanitizers} -fno-omit-frame-pointer -O1 ${_mend_debug_info})
  add_link_options(${_mend_sanitizers})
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

# every program of a sanitizer build carries the runtimes' defaults and the suppressions of
# tools/sanitizer/, so that tests, the mend processes they start and runs by hand all use them
if(_mend_sanitizers)
  file(READ tools/sanitizer/lsan.supp MEND_LSAN_SUPPRESSIONS)
  file(READ tools/sanitizer/tsan.supp MEND_TSAN_SUPPRESSIONS)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS tools/sanitizer/lsan.supp
                                                                 tools/sanitizer/tsan.supp)
  configure_file(tools/sanitizer/sanitizer_options.cc.in sanitizer_options.cc @ONLY)
  add_library(mend_sanitizer_options OBJECT ${CMAKE_BINARY_DIR}/sanitizer_options.cc)
  function(mend_add_sanitizer_options dir)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target IN LISTS targets)
      get_target_property(type ${target} TYPE)
      if(type STREQUAL "EXECUTABLE")
        target_sources(${target} PRIVATE $<TARGET_OBJECTS:mend_sanitizer_options>)
      endif()
    endforeach()
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    foreach(subdir IN LISTS subdirs)
      mend_add_sanitizer_options(${subdir})
    endforeach()
  endfunction()
  mend_add_sanitizer_options(${CMAKE_SOURCE_DIR})
endif()

install(DIRECTORY mjcf DESTINATION share/mend)
install(DIRECTORY core/knowledge DESTINATION share/mend/core)
