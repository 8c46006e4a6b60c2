add_executable(bench_sim step_bench.cc move_to_bench.cc)
target_link_libraries(bench_sim PRIVATE mend_sim benchmark::benchmark_main)
target_compile_definitions(bench_sim PRIVATE MEND_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}")
