# libFuzzer targets, one per parser (-DMEND_FUZZ=ON, clang only; in the sanitizer build, e.g.
#   CC=clang CXX=clang++ cmake -S . -B build-san -G Ninja -DMEND_SANITIZE=ON -DMEND_FUZZ=ON
#   ninja -C build-san mend_fuzzers && ctest --test-dir build-san -L fuzz
# ). Each links the parser libraries only (no MuJoCo, OpenCV or GL). The CTest label `fuzz`
# runs each on its seed corpus (fuzz/corpus/TARGET/, with every crasher found so far) and
# then for MEND_FUZZ_SECONDS; a crash, leak, timeout or out-of-memory fails the test.
set(MEND_FUZZ_SECONDS 30 CACHE STRING "How long the fuzz tests run each target")

set(_mend_fuzzers
  kb_parser_fuzzer:mend_knowledge
  plan_parser_fuzzer:mend_knowledge
  outcome_model_parser_fuzzer:mend_outcome_models
  test_matrix_fuzzer:mend_outcome_models
  campaign_config_fuzzer:mend_campaign_config
  json_lines_fuzzer:mend_campaign_io
  policy_message_fuzzer:mend_policy_messages
)
add_custom_target(mend_fuzzers)
foreach(entry IN LISTS _mend_fuzzers)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 library)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${library})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(mend_fuzzers ${name})
  string(REPLACE "_fuzzer" "" corpus "${name}")
  add_test(NAME fuzz_${corpus}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${name}>
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus}
                   ${CMAKE_CURRENT_BINARY_DIR}/work/${corpus} ${MEND_FUZZ_SECONDS})
  math(EXPR _timeout "${MEND_FUZZ_SECONDS} * 2 + 120")
  set_tests_properties(fuzz_${corpus} PROPERTIES LABELS fuzz TIMEOUT ${_timeout}
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endforeach()
