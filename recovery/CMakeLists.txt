# mend_outcome_models: outcome-model files and test matrices, parsed and checked against the
# knowledge; no actions or executive (fuzz/ links it alone).
add_library(mend_outcome_models
  outcome_model.cc
  outcome_model_parser.cc
  outcome_model_writer.cc
  outcome_model_loader.cc
  test_matrix.cc
)
target_link_libraries(mend_outcome_models PUBLIC mend_knowledge)

# mend_recovery: failure reason analysis, DECIDER, MOA, PLAN-PATCHER. No MuJoCo, OpenCV or GL.
add_library(mend_recovery
  failure_tree.cc
  failure_tree_builder.cc
  failure_tree_dot.cc
  explanation.cc
  plan_patcher.cc
  decider.cc
  fra_recovery_handler.cc
  mend_recovery_handler.cc
  moa_recovery_handler.cc
  multiple_outcome_analysis.cc
  bayes_outcome_analysis.cc
  outcome_belief.cc
  policy.cc
  replan_recovery_handler.cc
  retry_recovery_handler.cc
  recovery_episode.cc
  test_selection.cc
  test_policy.cc
)
target_link_libraries(mend_recovery PUBLIC mend_outcome_models mend_core)

