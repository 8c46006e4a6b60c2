# mend_campaign_records: what a trial writes (its JSON record).
add_library(mend_campaign_records
  policy_run_json.cc
  recovery_json.cc
  trace_json.cc
  trial_record.cc
)
target_include_directories(mend_campaign_records PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_campaign_records PUBLIC mend_campaign_trial
                      nlohmann_json::nlohmann_json)
