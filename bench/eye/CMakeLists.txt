add_executable(bench_eye eye_bench.cc)
target_link_libraries(bench_eye PRIVATE mend_sim mend_render benchmark::benchmark_main)
target_compile_definitions(bench_eye PRIVATE MEND_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}")
