# tools/slurm/ on a one-node Slurm cluster that the test starts on localhost (needs root and the
# Debian packages slurm-wlm and munge). Leave it out with `ctest -LE slurm`.
add_test(NAME slurm_campaign
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_campaign_test.sh $<TARGET_FILE:mend>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_campaign PROPERTIES
                     LABELS slurm
                     TIMEOUT 600
                     PROCESSORS 2
                     ENVIRONMENT "MEND_DATA_DIR=${PROJECT_SOURCE_DIR}")
