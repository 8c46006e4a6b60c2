mend_add_test(tools_mend_cli_test SOURCES mend_cli_test.cc LIBS mend_cli)
target_compile_definitions(tools_mend_cli_test PRIVATE MEND_BINARY="$<TARGET_FILE:mend>")
add_dependencies(tools_mend_cli_test mend)
mend_add_test(tools_eye_cli_test SOURCES eye_cli_test.cc LIBS ${OpenCV_LIBS})
target_include_directories(tools_eye_cli_test PRIVATE ${PROJECT_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
target_compile_options(tools_eye_cli_test PRIVATE -Wno-deprecated-enum-enum-conversion)
target_compile_definitions(tools_eye_cli_test PRIVATE MEND_BINARY="$<TARGET_FILE:mend>")
add_dependencies(tools_eye_cli_test mend)
mend_add_test(tools_run_cli_test SOURCES run_cli_test.cc LIBS mend_cli)
target_compile_definitions(tools_run_cli_test PRIVATE MEND_BINARY="$<TARGET_FILE:mend>")
add_dependencies(tools_run_cli_test mend)
mend_add_test(tools_scenario_cli_test SOURCES scenario_cli_test.cc LIBS mend_cli)
target_compile_definitions(tools_scenario_cli_test PRIVATE MEND_BINARY="$<TARGET_FILE:mend>")
add_dependencies(tools_scenario_cli_test mend)
mend_add_test(tools_moa_scenario_cli_test SOURCES moa_scenario_cli_test.cc LIBS mend_cli)
target_compile_definitions(tools_moa_scenario_cli_test PRIVATE MEND_BINARY="$<TARGET_FILE:mend>")
add_dependencies(tools_moa_scenario_cli_test mend)
mend_add_test(tools_check_cli_test SOURCES check_cli_test.cc LIBS mend_cli)
target_compile_definitions(tools_check_cli_test PRIVATE MEND_BINARY="$<TARGET_FILE:mend>")
add_dependencies(tools_check_cli_test mend)
mend_add_test(tools_tests_min_cli_test SOURCES tests_min_cli_test.cc LIBS mend_cli)
target_compile_definitions(tools_tests_min_cli_test PRIVATE MEND_BINARY="$<TARGET_FILE:mend>")
add_dependencies(tools_tests_min_cli_test mend)
mend_add_test(tools_discover_cli_test SOURCES discover_cli_test.cc LIBS mend_cli)
target_compile_definitions(tools_discover_cli_test PRIVATE MEND_BINARY="$<TARGET_FILE:mend>")
add_dependencies(tools_discover_cli_test mend)
mend_add_test(tools_learn_cli_test SOURCES learn_cli_test.cc LIBS mend_cli)
target_compile_definitions(tools_learn_cli_test PRIVATE MEND_BINARY="$<TARGET_FILE:mend>")
add_dependencies(tools_learn_cli_test mend)
mend_add_test(tools_outcome_model_cli_test SOURCES outcome_model_cli_test.cc LIBS mend_cli)
target_compile_definitions(tools_outcome_model_cli_test PRIVATE MEND_BINARY="$<TARGET_FILE:mend>")
add_dependencies(tools_outcome_model_cli_test mend)
add_subdirectory(campaign)
# heavy: each SmokeCampaign case runs the whole smoke campaign (30 trials x 6 policies) in a
# process of its own: 115-182 s each under ASan, 884 s of the 2,109 s the sanitizer suite's
# tests took together, and 270 of its 1,180 CPU seconds (2 shared cores, 2026-12-22). The
# sanitizer run of .ci/run leaves them out (-LE 'slurm|heavy'); the campaign code still runs
# under ASan there in the shard, resume, SIGINT, --jobs and kill-and-resume tests (smaller
# campaigns), and the normal build runs these too.
mend_add_test(tools_campaign_cli_test SOURCES campaign_cli_test.cc LIBS nlohmann_json::nlohmann_json
              HEAVY "SmokeCampaign.*")
target_include_directories(tools_campaign_cli_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(tools_campaign_cli_test PRIVATE MEND_BINARY="$<TARGET_FILE:mend>")
add_dependencies(tools_campaign_cli_test mend)
# A campaign directory nothing corrupts: one writer, a user's files kept, merge and resume checks
# (small campaigns: 4 trials of none and mend, without pictures, but for one case).
mend_add_test(tools_campaign_dir_cli_test SOURCES campaign_dir_cli_test.cc
              LIBS nlohmann_json::nlohmann_json)
target_include_directories(tools_campaign_dir_cli_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(tools_campaign_dir_cli_test PRIVATE MEND_BINARY="$<TARGET_FILE:mend>")
add_dependencies(tools_campaign_dir_cli_test mend)
# Script tests of the mend binary on the smoke campaign: NAME runs NAME.sh MEND CONFIG WORKDIR.
# Heavy (whole campaigns): left out of the sanitizer build's run.
function(mend_add_campaign_script_test name timeout)
  add_test(NAME tools_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh $<TARGET_FILE:mend>
                   ${PROJECT_SOURCE_DIR}/bench/campaigns/smoke.toml ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(tools_${name} PROPERTIES TIMEOUT ${timeout} LABELS heavy
                       ENVIRONMENT "MEND_DATA_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
# five SIGKILLs at random moments of a campaign, each resumed: the bytes of an uninterrupted run
mend_add_campaign_script_test(kill_resume_test 900)
# discovery and campaign bytes for --jobs 1, 2 and 8
mend_add_campaign_script_test(jobs_determinism_test 1200)
# `mend falsify` killed three times and interrupted once, resumed: an uninterrupted run's bytes
mend_add_campaign_script_test(falsify_kill_resume_test 900)
# `mend falsify` with each iteration run as shard tasks (ce and ams): an unsharded run's bytes;
# an edited shard file and bad flags refused
mend_add_campaign_script_test(falsify_shard_test 900)
# `mend falsify` through the binary: its files, replays, --jobs, --compare and bad input. Heavy:
# the searches (the bad-input case runs one small search)
mend_add_test(tools_falsify_cli_test SOURCES falsify_cli_test.cc LIBS nlohmann_json::nlohmann_json
              HEAVY "FalsifyCli.WritesItsFiles*:FalsifyCli.TheSameBytes*:FalsifyCli.Compare*")
target_include_directories(tools_falsify_cli_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(tools_falsify_cli_test PRIVATE MEND_BINARY="$<TARGET_FILE:mend>")
add_dependencies(tools_falsify_cli_test mend)
# external policies (Python processes) and a registered C++ policy, through the binary. Heavy:
# the whole campaigns, and the faults but three (the sanitizer run keeps not-json, exit and a
# bad handshake, with the config errors and `mend run --policy-command`)
mend_add_test(tools_external_policy_cli_test SOURCES external_policy_cli_test.cc
  LIBS nlohmann_json::nlohmann_json
  HEAVY "ExternalPolicyCampaign.*:RegisteredPolicy.*:*/unknown_verb:*/unknown_key:*/unknown_action:*/wrong_arity:*/unknown_test:*/bad_explanation:*/bad_outcome:*/slow:*/crash:*/huge_line:*/exit_hello")
target_include_directories(tools_external_policy_cli_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(tools_external_policy_cli_test PRIVATE MEND_BINARY="$<TARGET_FILE:mend>")
add_dependencies(tools_external_policy_cli_test mend)
# every message of a small campaign under a recording Python policy, against schema/
add_test(NAME tools_external_schema_check
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/external/schema_check_test.py
                 $<TARGET_FILE:mend> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_external_schema_check PROPERTIES TIMEOUT 300
                     ENVIRONMENT "MEND_DATA_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
