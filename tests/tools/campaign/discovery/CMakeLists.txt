mend_add_test(tools_outcome_discovery_test SOURCES outcome_discovery_test.cc
              LIBS mend_campaign_discovery)
mend_add_test(tools_state_clusters_test SOURCES state_clusters_test.cc
              LIBS mend_campaign_discovery)
