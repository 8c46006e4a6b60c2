mend_add_test(tools_statistics_test SOURCES statistics_test.cc LIBS mend_campaign_summary)
mend_add_test(tools_campaign_summary_test SOURCES campaign_summary_test.cc
              LIBS mend_campaign_summary mend_campaign_io)
target_compile_definitions(tools_campaign_summary_test
                           PRIVATE MEND_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
