# mend_policy_messages: a policy's messages, parsed; no MuJoCo, OpenCV or GL (fuzz/ links it
# alone).
add_library(mend_policy_messages policy_message.cc)
target_include_directories(mend_policy_messages PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_policy_messages PUBLIC mend_knowledge nlohmann_json::nlohmann_json)

# mend_campaign_external: external recovery policies, a process over stdin/stdout JSON lines
# (protocol.md): the process, the connection a worker thread keeps to it, mend's messages, and
# the recovery handler that speaks for the policy.
add_library(mend_campaign_external
  external_recovery_handler.cc
  policy_connection.cc
  policy_process.cc
  protocol_messages.cc
)
target_include_directories(mend_campaign_external PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_campaign_external PUBLIC mend_campaign_records mend_policy_messages
                      nlohmann_json::nlohmann_json)
target_compile_definitions(mend_campaign_external PRIVATE MEND_VERSION="${PROJECT_VERSION}")
