mend_add_test(tools_outcome_discovery_test SOURCES outcome_discovery_test.cc
              LIBS mend_campaign_discovery)
