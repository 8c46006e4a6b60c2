mend_add_test(tools_mend_cli_test SOURCES mend_cli_test.cc LIBS mend_cli)
target_compile_definitions(tools_mend_cli_test PRIVATE MEND_BINARY="$<TARGET_FILE:mend>")
add_dependencies(tools_mend_cli_test mend)
