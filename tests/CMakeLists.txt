# GoogleTest suites, mirroring the source folders; each registered with CTest.
# HEAVY: a GoogleTest filter (e.g. "Suite.*") of the cases to label `heavy`, long end-to-end
# runs that the sanitizer build's run in .ci/run leaves out (-LE 'slurm|heavy'); every other
# build runs them like the rest.
function(mend_add_test name)
  cmake_parse_arguments(ARG "" "HEAVY" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MEND_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}")
  if(ARG_HEAVY)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${name}:"
                         TEST_FILTER "-${ARG_HEAVY}"
                         PROPERTIES ENVIRONMENT "MEND_DATA_DIR=${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${name}:"
                         TEST_FILTER "${ARG_HEAVY}"
                         PROPERTIES ENVIRONMENT "MEND_DATA_DIR=${PROJECT_SOURCE_DIR}" LABELS heavy)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${name}:"
                         PROPERTIES ENVIRONMENT "MEND_DATA_DIR=${PROJECT_SOURCE_DIR}")
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(recovery)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(tools)
add_subdirectory(slurm)
add_subdirectory(wall)
add_subdirectory(bad_inputs)
add_subdirectory(python)
