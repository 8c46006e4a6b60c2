add_executable(bench_render render_bench.cc)
target_link_libraries(bench_render PRIVATE mend_sim mend_render benchmark::benchmark_main)
target_compile_definitions(bench_render PRIVATE MEND_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}")
