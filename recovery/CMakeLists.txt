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
  replan_recovery_handler.cc
  retry_recovery_handler.cc
  recovery_episode.cc
  test_selection.cc
  test_policy.cc
)
target_link_libraries(mend_recovery PUBLIC mend_outcome_models mend_core)


# mend_policies: the registry (policy.cc) and every policy of policies/, one file each. A
# policy registers itself at static initialisation, so nothing refers to its file: link
# mend_recovery_policies, which takes this archive whole (no registration is dropped).
file(GLOB _mend_policy_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/policies/*.cc)
add_library(mend_policies policy.cc ${_mend_policy_sources})
target_link_libraries(mend_policies PUBLIC mend_recovery)
add_library(mend_recovery_policies INTERFACE)
target_link_libraries(mend_recovery_policies INTERFACE
                      "$<LINK_LIBRARY:WHOLE_ARCHIVE,mend_policies>" mend_recovery)
