# executive benchmarks: a plan run through the executive on the scripted operative module
add_executable(core_executive_bench executive_bench.cc)
target_link_libraries(core_executive_bench PRIVATE mend_core_testing benchmark::benchmark_main)
target_compile_definitions(core_executive_bench PRIVATE MEND_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}")
