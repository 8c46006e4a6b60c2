mend_add_test(tools_falsify_latent_world_test SOURCES latent_world_test.cc
              LIBS mend_campaign_falsify)
mend_add_test(tools_falsify_search_test SOURCES search_test.cc LIBS mend_campaign_falsify)
mend_add_test(tools_falsify_scoring_test SOURCES trial_score_test.cc failure_modes_test.cc
              LIBS mend_campaign_falsify)
mend_add_test(tools_falsify_shards_test SOURCES falsify_shards_test.cc LIBS mend_campaign_falsify)
