# mend_sim: the MuJoCo boundary (model loading, servos, ARM action units, error sources,
# ground truth for scoring).
add_library(mend_sim
  arm_kinematics.cc
  camera_calibration_error.cc
  eye_evaluation.cc
  error_sources.cc
  ground_truth.cc
  joint_trajectory.cc
  model_loader.cc
  mujoco_arm.cc
  mujoco_errors.cc
  mujoco_eye.cc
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
