# tools/campaign/: the experiment layer (mend_experiment): one trial under a policy, worlds
# sampled from a config, the indexed parallel runner, outcome discovery, campaigns, records,
# summaries and the report. tools/cli/: the thin `mend` subcommands (mend_cli) and the binary.
add_subdirectory(campaign)
add_subdirectory(cli)
