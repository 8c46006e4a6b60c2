# executive benchmarks (helper for issue 3)
