# mend_campaign_inputs: the files a campaign reads (config TOML, results JSONL), parsed without
# MuJoCo, OpenCV or GL, so that tests and fuzz targets (fuzz/) link them alone.
add_library(mend_campaign_inputs
  campaign_config.cc
  config_reader.cc
  config_schema.cc
  distribution.cc
  json_lines.cc
  servo_reader.cc
  toml_shape.cc
)
target_include_directories(mend_campaign_inputs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_campaign_inputs PUBLIC mend_knowledge nlohmann_json::nlohmann_json
                      tomlplusplus::tomlplusplus)

# mend_experiment: joins the world (sim/), MEND (core/) and the recovery policies (recovery/).
add_library(mend_experiment
  atomic_file.cc
  campaign_files.cc
  campaign_finish.cc
  campaign_runner.cc
  campaign_summary.cc
  campaign_trial.cc
  canonical_toml.cc
  data_dir.cc
  discovery_report.cc
  eye_campaign.cc
  failure_tree_files.cc
  indexed_runner.cc
  outcome_discovery.cc
  outcome_discovery_handler.cc
  outcome_discovery_tables.cc
  outcome_pictures.cc
  policy_run.cc
  provenance.cc
  recovery_json.cc
  report.cc
  report_html.cc
  report_json.cc
  report_reader.cc
  report_sections.cc
  statistics.cc
  svg_axes.cc
  svg_chart.cc
  trace_json.cc
  trial_record.cc
  true_causes.cc
  world_sampler.cc
)
target_include_directories(mend_experiment PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_experiment PUBLIC mend_campaign_inputs mend_sim mend_recovery mend_core
                      nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
target_compile_definitions(mend_experiment PRIVATE MEND_SOURCE_DATA_DIR="${MEND_SOURCE_DATA_DIR}"
                           MEND_VERSION="${PROJECT_VERSION}")
