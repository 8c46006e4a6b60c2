# tests for recovery/ (and the FRA-ROUTINEs of core/actions/, which only recovery/ consumes)
foreach(suite failure_tree failure_tree_builder explanation plan_patcher failure_tree_dot
              fra_recovery_handler policy fra_tests)
  mend_add_test(recovery_${suite}_test
    SOURCES ${suite}_test.cc
    LIBS mend_recovery mend_core_testing)
endforeach()
