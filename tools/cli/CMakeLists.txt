# the mend command-line program: thin subcommands over the experiment layer
add_library(mend_cli
  campaign_progress.cc
  campaign_setup.cc
  cmd_campaign.cc
  cmd_check.cc
  cmd_discover.cc
  cmd_falsify.cc
  cmd_eye_eval.cc
  cmd_learn.cc
  cmd_run.cc
  cmd_scenario.cc
  cmd_selftest.cc
  cmd_snapshot.cc
  cmd_tests_min.cc
  option_checks.cc
  policy_run_text.cc
  recovery_text.cc
  trace_text.cc
  trial_video.cc
)
target_include_directories(mend_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_cli PUBLIC mend_experiment mend_sim mend_recovery mend_core CLI11::CLI11
                      nlohmann_json::nlohmann_json)

add_executable(mend main.cc)
target_link_libraries(mend PRIVATE mend_cli)
target_compile_definitions(mend PRIVATE MEND_VERSION="${PROJECT_VERSION}")
# the binary stays at build/tools/mend, where the README and scripts name it
set_target_properties(mend PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tools")
install(TARGETS mend RUNTIME DESTINATION bin)
