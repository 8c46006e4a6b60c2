# mend_campaign_discovery: outcome discovery (an action run many times under sampled errors,
# its outcome model scored against physics) on the campaign runner.
add_library(mend_campaign_discovery
  discovery_report.cc
  outcome_discovery.cc
  outcome_discovery_handler.cc
  outcome_discovery_tables.cc
  state_clusters.cc
)
target_include_directories(mend_campaign_discovery PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_campaign_discovery PUBLIC mend_campaign_runner mend_campaign_trial)
