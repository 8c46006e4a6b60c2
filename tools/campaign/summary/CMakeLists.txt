# mend_campaign_summary: the statistics and summary.json, from records. No MuJoCo, OpenCV, GL
# or sim/.
add_library(mend_campaign_summary campaign_summary.cc statistics.cc)
target_include_directories(mend_campaign_summary PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_campaign_summary PUBLIC mend_campaign_config
                      nlohmann_json::nlohmann_json)
