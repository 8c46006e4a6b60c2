# mend_campaign_trial: a world sampled from a config, run under a recovery policy, and the true
# causes of its failures.
add_library(mend_campaign_trial campaign_policies.cc injection_targets.cc oracle_recovery_handler.cc outcome_models.cc
            policy_run.cc true_causes.cc world_sampler.cc)
target_include_directories(mend_campaign_trial PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_campaign_trial PUBLIC mend_campaign_config mend_sim
                      mend_recovery_policies)
