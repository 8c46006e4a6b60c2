# the mend command-line program
add_library(mend_cli
  atomic_file.cc
  cmd_check.cc
  cmd_run.cc
  cmd_scenario.cc
  cmd_eye_eval.cc
  cmd_selftest.cc
  cmd_snapshot.cc
  cmd_tests_min.cc
  data_dir.cc
  recovery_json.cc
  recovery_text.cc
  trace_json.cc
  trace_text.cc
  trial_runner.cc
  trial_video.cc
)
target_include_directories(mend_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_cli PUBLIC mend_sim mend_recovery mend_core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(mend_cli PRIVATE MEND_SOURCE_DATA_DIR="${MEND_SOURCE_DATA_DIR}")

add_executable(mend main.cc)
target_link_libraries(mend PRIVATE mend_cli)
target_compile_definitions(mend PRIVATE MEND_VERSION="${PROJECT_VERSION}")
install(TARGETS mend RUNTIME DESTINATION bin)

# `mend discover`
target_sources(mend_cli PRIVATE cmd_discover.cc discovery_report.cc)
target_link_libraries(mend_cli PUBLIC mend_discovery)
