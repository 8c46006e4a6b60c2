# failure reason analysis benchmarks: building and pruning the scenario trees
add_executable(recovery_failure_tree_bench failure_tree_bench.cc)
target_link_libraries(recovery_failure_tree_bench
  PRIVATE mend_recovery_policies mend_core_testing benchmark::benchmark_main)
target_compile_definitions(recovery_failure_tree_bench
  PRIVATE MEND_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}")
