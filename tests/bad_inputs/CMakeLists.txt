# The bad-input catalogue (tests/README.md): one CTest test per line of cases.txt.
mend_add_test(bad_inputs_test SOURCES bad_inputs_test.cc)
target_compile_definitions(bad_inputs_test PRIVATE MEND_BINARY="$<TARGET_FILE:mend>"
                           BAD_INPUTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(bad_inputs_test mend)
# a new case rebuilds the test, so that its tests are discovered again
set_source_files_properties(bad_inputs_test.cc PROPERTIES OBJECT_DEPENDS
                            ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt)
