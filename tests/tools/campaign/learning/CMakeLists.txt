mend_add_test(tools_beta_posterior_test SOURCES beta_posterior_test.cc LIBS mend_campaign_learning)
mend_add_test(tools_outcome_learning_test SOURCES outcome_learning_test.cc
              LIBS mend_campaign_learning)
mend_add_test(tools_anomaly_calibration_test SOURCES anomaly_calibration_test.cc
              LIBS mend_campaign_learning)
mend_add_test(tools_named_states_test SOURCES named_states_test.cc LIBS mend_campaign_learning)
