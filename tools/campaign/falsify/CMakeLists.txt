# mend_campaign_falsify: `mend falsify`, a search for the worlds where recovery fails: latent
# worlds, the score, the searches (mc, ce, ams), failure modes and the search's directory.
add_library(mend_campaign_falsify
  ams_search.cc
  ce_search.cc
  failure_modes.cc
  falsify_lines.cc
  falsify_modes_json.cc
  falsify_run.cc
  falsify_shards.cc
  gaussian_family.cc
  latent_world.cc
  normal_math.cc
  search.cc
  trial_score.cc
)
target_include_directories(mend_campaign_falsify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_campaign_falsify PUBLIC mend_campaign_runner)
