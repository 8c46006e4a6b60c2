# tools/campaign/: the experiment layer, one library per sub-folder (README.md). The links say
# which way the layers depend, and the linker holds them to it:
#   io, config             read and write files; no MuJoCo, OpenCV or GL
#   summary, report        statistics, summary.json and the HTML/SVG report, from files only
#   trial, records         a sampled world run under a policy (sim/, recovery/), and its record
#   external               external policies: a process over stdin/stdout JSON lines
#   pictures               failure trees and snapshots (render/)
#   runner                 campaigns on worker threads: files, resume, shards, merge
#   discovery              outcome discovery on the runner
#   falsify                a search for the worlds where recovery fails, on the runner
#   learning               outcome models fitted to discovery's readings
add_subdirectory(io)
add_subdirectory(config)
add_subdirectory(summary)
add_subdirectory(report)
add_subdirectory(trial)
add_subdirectory(records)
add_subdirectory(external)
add_subdirectory(pictures)
add_subdirectory(runner)
add_subdirectory(discovery)
add_subdirectory(falsify)
add_subdirectory(learning)

# mend_experiment: everything above, for the command line (tools/cli/) and the benchmarks
add_library(mend_experiment INTERFACE)
target_link_libraries(mend_experiment INTERFACE mend_campaign_runner mend_campaign_discovery
                      mend_campaign_falsify mend_campaign_learning)
