# Tests of tools/campaign/, one folder per library; each test links only the library it tests
# (the statistics and chart tests link no MuJoCo, OpenCV, GL or sim/).
add_subdirectory(config)
add_subdirectory(io)
add_subdirectory(summary)
add_subdirectory(report)
add_subdirectory(external)
add_subdirectory(trial)
add_subdirectory(runner)
add_subdirectory(discovery)
add_subdirectory(learning)
add_subdirectory(falsify)
