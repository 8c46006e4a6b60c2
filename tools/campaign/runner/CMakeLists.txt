# mend_campaign_runner: campaigns on worker threads (the indexed runner), their directory and
# files, resume, shards, merge, provenance, and the EYE's evaluation on the same runner.
add_library(mend_campaign_runner
  campaign_dir.cc
  campaign_files.cc
  campaign_finish.cc
  campaign_runner.cc
  campaign_trial.cc
  eye_evaluation_runner.cc
  indexed_runner.cc
  provenance.cc
)
target_include_directories(mend_campaign_runner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_campaign_runner PUBLIC mend_campaign_records mend_campaign_external
                      mend_campaign_pictures
                      mend_campaign_report mend_campaign_summary mend_campaign_io)
target_compile_definitions(mend_campaign_runner PRIVATE MEND_VERSION="${PROJECT_VERSION}")
