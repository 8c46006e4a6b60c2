# tests for recovery/ (and the FRA-ROUTINEs of core/actions/, which only recovery/ consumes)
foreach(suite failure_tree failure_tree_builder explanation plan_patcher failure_tree_dot
              fra_recovery_handler policy fra_tests retry_recovery_handler
              replan_recovery_handler)
  mend_add_test(recovery_${suite}_test
    SOURCES ${suite}_test.cc
    LIBS mend_recovery_policies mend_core_testing)
endforeach()
mend_add_test(recovery_test_matrix_test SOURCES test_matrix_test.cc LIBS mend_recovery)
mend_add_test(recovery_test_selection_test SOURCES test_selection_test.cc LIBS mend_recovery)
mend_add_test(recovery_test_policy_test SOURCES test_policy_test.cc LIBS mend_recovery)
mend_add_test(recovery_outcome_model_parser_test
  SOURCES outcome_model_parser_test.cc outcome_model_loader_test.cc outcome_model_writer_test.cc
          outcome_model_learned_parser_test.cc
  LIBS mend_recovery)
mend_add_test(recovery_multiple_outcome_analysis_test SOURCES multiple_outcome_analysis_test.cc
  LIBS mend_recovery)
mend_add_test(recovery_mend_recovery_handler_test SOURCES mend_recovery_handler_test.cc
  LIBS mend_recovery_policies mend_core_testing)
mend_add_test(recovery_bayes_outcome_analysis_test SOURCES bayes_outcome_analysis_test.cc
  LIBS mend_recovery)
mend_add_test(recovery_human_aid_recovery_test SOURCES human_aid_recovery_test.cc
  LIBS mend_recovery)
