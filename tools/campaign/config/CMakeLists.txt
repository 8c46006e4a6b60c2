# mend_campaign_config: campaign configs (TOML) read, checked and written back canonically. No
# MuJoCo, OpenCV or GL: fuzz/ links it alone.
add_library(mend_campaign_config
  campaign_config.cc
  canonical_toml.cc
  config_reader.cc
  config_schema.cc
  distribution.cc
  external_policies.cc
  servo_reader.cc
  toml_shape.cc
)
target_include_directories(mend_campaign_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_campaign_config PUBLIC mend_knowledge tomlplusplus::tomlplusplus)
