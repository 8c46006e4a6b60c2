# mend_campaign_learning: outcome models fitted to outcome discovery's readings (`mend learn`).
add_library(mend_campaign_learning beta_posterior.cc outcome_learning.cc anomaly_calibration.cc
            named_states.cc)
target_include_directories(mend_campaign_learning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_campaign_learning PUBLIC mend_campaign_discovery mend_campaign_summary
                      mend_outcome_models mend_recovery)
