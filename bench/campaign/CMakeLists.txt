add_executable(bench_campaign campaign_bench.cc trial_physics.cc)
target_link_libraries(bench_campaign PRIVATE mend_experiment benchmark::benchmark_main)
target_compile_definitions(bench_campaign PRIVATE MEND_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}")
add_executable(bench_campaign_memory campaign_memory.cc)
target_link_libraries(bench_campaign_memory PRIVATE mend_experiment)
target_compile_definitions(bench_campaign_memory PRIVATE MEND_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}")
# bench_campaign_generate: a synthetic campaign of N trials as S shards, for million.sh
add_executable(bench_campaign_generate campaign_generate.cc)
target_link_libraries(bench_campaign_generate PRIVATE mend_campaign_runner)
target_compile_definitions(bench_campaign_generate PRIVATE
                           MEND_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}")
# million.sh at a small size, so that the generator, the merge and the report cannot rot
# (in /tmp, one directory per build tree: million.sh refuses one inside the repository)
if(MEND_BUILD_TESTS)
  string(MD5 build_id "${CMAKE_BINARY_DIR}")
  add_test(NAME bench_campaign_million_small
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/million.sh --trials 200 --shards 4
                   --dir /tmp/mend_bench_million_small_${build_id} --mend $<TARGET_FILE:mend>
                   --generate $<TARGET_FILE:bench_campaign_generate>)
  set_tests_properties(bench_campaign_million_small PROPERTIES TIMEOUT 300
                       ENVIRONMENT "MEND_DATA_DIR=${PROJECT_SOURCE_DIR}")
endif()
