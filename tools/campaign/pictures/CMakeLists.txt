# mend_campaign_pictures: failure trees (DOT/SVG) and snapshots of outcomes.
add_library(mend_campaign_pictures failure_tree_files.cc outcome_pictures.cc)
target_include_directories(mend_campaign_pictures PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_campaign_pictures PUBLIC mend_campaign_io mend_sim mend_render
                      mend_recovery)
