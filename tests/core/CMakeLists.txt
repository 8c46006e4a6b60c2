mend_add_test(core_operative_test SOURCES operative/completion_test.cc LIBS mend_core)
