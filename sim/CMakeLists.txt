# mend_sim: the world. physics/ is the MuJoCo boundary (loading, stepping, servos, contacts);
# units/ the ARM and EYE operative units; errors/ the error sources; truth/ ground truth for
# scoring (task scores, the outcome labeller, LOCATE's evaluation); episodes/ a seeded trial and
# the set-ups built on it (scenarios, outcome cases, the self-test). Knows no recovery policy.
add_library(mend_sim
  physics/contacts.cc
  physics/data_pool.cc
  physics/joint_trajectory.cc
  physics/model_loader.cc
  physics/mujoco_errors.cc
  physics/robot_geometry.cc
  physics/robot_index.cc
  physics/scene_stations.cc
  physics/servo.cc
  physics/world.cc
  units/arm_kinematics.cc
  units/mujoco_arm.cc
  units/mujoco_eye.cc
  errors/action_servo_injector.cc
  errors/camera_calibration_error.cc
  errors/error_sources.cc
  errors/random_stream.cc
  errors/rock_placement.cc
  errors/rock_variation.cc
  errors/station_survey.cc
  truth/eye_evaluation.cc
  truth/ground_truth.cc
  truth/outcome_labeller.cc
  truth/failure_witness.cc
  truth/rock_visibility.cc
  truth/outcome_truth.cc
  truth/task_score.cc
  episodes/outcome_setup.cc
  episodes/scenarios.cc
  episodes/selftest.cc
  episodes/trial.cc
)
target_include_directories(mend_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_sim PUBLIC mend_core mend_render mujoco::mujoco PRIVATE Eigen3::Eigen)
