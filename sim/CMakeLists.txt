# mend_sim: the MuJoCo boundary (model loading, servos, ARM action units, error sources,
# ground truth for scoring).
add_library(mend_sim
  arm_kinematics.cc
  camera_calibration_error.cc
  contacts.cc
  eye_evaluation.cc
  error_sources.cc
  ground_truth.cc
  joint_trajectory.cc
  model_loader.cc
  mujoco_arm.cc
  mujoco_errors.cc
  mujoco_eye.cc
  outcome_labeller.cc
  outcome_truth.cc
  outcome_setup.cc
  robot_index.cc
  rock_variation.cc
  rock_placement.cc
  scenarios.cc
  scene_stations.cc
  selftest.cc
  servo.cc
  task_score.cc
  trial.cc
  world.cc
)
target_include_directories(mend_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_sim PUBLIC mend_core mend_render mujoco::mujoco PRIVATE Eigen3::Eigen)

# outcome discovery (`mend discover`): runs MEND's multiple outcome analysis (recovery/) inside
# trials and scores it against ground truth
add_library(mend_discovery
  outcome_discovery.cc
  outcome_discovery_handler.cc
  outcome_discovery_tables.cc
)
target_include_directories(mend_discovery PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_discovery PUBLIC mend_sim mend_recovery mujoco::mujoco)
