# mend_knowledge: reading MEND's knowledge (knowledge base, plans) and what every input parser
# shares (text files, numbers, diagnostics). No actions or executive: fuzz/ links it alone.
add_library(mend_knowledge
  check.cc
  diagnostic.cc
  knowledge_loader.cc
  number_text.cc
  suggest.cc
  text_file.cc
  kb/kb_parser.cc
  kb/knowledge_base.cc
  kb/proposition.cc
  kb/sexpr.cc
  kb/statement.cc
  kb/symbol.cc
  operative/completion.cc
  plan/instantiate.cc
  plan/plan.cc
  plan/plan_lexer.cc
  plan/plan_parser.cc
  plan/plan_validator.cc
)
target_include_directories(mend_knowledge PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(mend_knowledge PUBLIC cxx_std_20)

# mend_core: MEND's kernel. Links no MuJoCo, OpenCV or GL (design.md, section 1).
add_library(mend_core
  actions/action_library.cc
  actions/action_routines.cc
  actions/approach.cc
  actions/belief_checks.cc
  actions/close_until_touch.cc
  actions/fra_tests.cc
  actions/grasp.cc
  actions/grasp_geometry.cc
  actions/letgo.cc
  actions/lift.cc
  actions/locate.cc
  actions/locate_relative_to_hand.cc
  actions/move_hand_to.cc
  actions/move_hand_to_grasp.cc
  actions/move_hand_to_grasp_perpendicular.cc
  actions/move_object_to.cc
  actions/open.cc
  actions/outcome_probes.cc
  actions/outcome_tests.cc
  actions/primitive.cc
  actions/recovery_moves.cc
  actions/search.cc
  actions/transport.cc
  exec/activity.cc
  exec/executive.cc
  exec/recovery_handler.cc
  exec/trace_printer.cc
  trace/execution_trace.cc
  world/world_model.cc
)
target_link_libraries(mend_core PUBLIC mend_knowledge)
target_include_directories(mend_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(mend_core PUBLIC cxx_std_20)

# Scripted operative modules for tests and benchmarks (a believable ARM and EYE, no physics).
add_library(mend_core_testing
  testing/scripted_arm.cc
  testing/scripted_eye.cc
  testing/scripted_failures.cc
  testing/scripted_world.cc
)
target_link_libraries(mend_core_testing PUBLIC mend_core)
