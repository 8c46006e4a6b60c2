# Google Benchmark programs; run them from the build tree, e.g.
#   build/bench/sim/bench_sim --benchmark_format=json
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(recovery)
add_subdirectory(campaign)
add_subdirectory(eye)
