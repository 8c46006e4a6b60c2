# mend_campaign_io: files written whole, JSON lines, the data directory and the CLI's error
# types. No MuJoCo, OpenCV or GL: fuzz/ links it alone.
add_library(mend_campaign_io atomic_file.cc data_dir.cc dir_lock.cc json_lines.cc)
target_include_directories(mend_campaign_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_campaign_io PUBLIC mend_knowledge nlohmann_json::nlohmann_json)
target_compile_definitions(mend_campaign_io PRIVATE MEND_SOURCE_DATA_DIR="${MEND_SOURCE_DATA_DIR}")
