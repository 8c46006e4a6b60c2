#include "sim/episodes/trial.h"

#include <mujoco/mujoco.h>

#include "sim/errors/station_survey.h"
#include "sim/physics/robot_geometry.h"
#include "sim/physics/scene_stations.h"
#include "sim/truth/ground_truth.h"

namespace mend::sim {
TrialResult RunTrial(const TrialConfig& config, const core::Knowledge& knowledge,
                     core::RecoveryHandler& recovery,
                     const std::vector<core::ExecutiveObserver*>& observers,
                     const StepHook& step_hook, const WorldReady& world_ready) {
  // settled once its scene is final (below): a reset before any step makes the same state
  World world(config.scene, 0);
  ErrorSources arm_errors(config.arm_errors, StreamSeed(config.seed, RandomStream::kArm));
  if (config.pot_offsets) arm_errors.set_pot_offsets(*config.pot_offsets);
  for (const auto& [move, offset] : config.servo_injections) {
    arm_errors.InjectServoErrorAtMove(move, offset);
  }
  CameraCalibrationError camera_error =
      config.camera_error_fixed
          ? *config.camera_error_fixed
          : CameraCalibrationError(config.camera_error,
                                   StreamSeed(config.seed, RandomStream::kCamera));

  if (config.obstacle_position) {
    const int obstacle = RequireBody(world.model(), "obstacle1", config.scene);
    world.mutable_model()->body_pos[3 * obstacle] = (*config.obstacle_position)[0];
    world.mutable_model()->body_pos[3 * obstacle + 1] = (*config.obstacle_position)[1];
  }
  bool settled = false;  // ApplyRockVariation puts the robot home and lets the scene settle
  ObjectStart start;
  if (!config.args.empty()) {
    start.body = BodyName(config.args[0]);
    const int body = mj_name2id(world.model(), mjOBJ_BODY, start.body.c_str());
    // a rock must be free to move: bad input before any step, not a trial that cannot lift it
    if (body >= 0 && start.body.rfind("rock", 0) == 0) {
      RequireRock(world.model(), start.body, config.scene);
    }
    if (body >= 0) {
      ApplyRockVariation(&world, body, config.rock);
      settled = true;
      if (config.rock_pose) PlaceRock(&world, body, *config.rock_pose);
      start.position = TrueBodyPosition(world, body);
    }
  }
  if (!settled) world.ResetToHome();
  if (step_hook) world.set_step_hook([&] { step_hook(world); });
  MujocoArm arm(&world, &arm_errors, config.arm);
  EyeConfig eye_config = config.eye;  // image noise from the trial's own stream
  eye_config.noise_seed = StreamSeed(config.seed, RandomStream::kImageNoise);
  MujocoEye eye(&world, &arm, &camera_error, eye_config);

  const core::ActionTuning tuning = WithRobotGeometry(world, config.tuning);
  const core::ActionLibrary actions = core::ActionLibrary::Jpl(tuning);
  core::Executive executive(knowledge, actions, arm, eye, recovery, config.executive);
  ActionServoInjector injector(&arm_errors, config.action_servo_injections);
  executive.AddObserver(&injector);
  for (core::ExecutiveObserver* observer : observers) executive.AddObserver(observer);
  if (world_ready) world_ready(&world, &arm_errors, &injector, &camera_error);
  const std::vector<core::StationDescriptor> stations =
      SurveyStations(SceneStations(world.model()), config.station_survey,
                     StreamSeed(config.seed, RandomStream::kStationSurvey));
  eye.set_known_stations(stations);  // the belief render draws them where MEND knows them
  core::PlanRequest request{config.plan, config.args, stations, {}, config.prior};

  TrialResult result;
  const double started = world.data()->time;
  result.run = executive.Run(request);
  // let the scene come to rest before judging it (a released rock falls, a held one hangs)
  world.StepFor(0.5);
  result.trace = executive.trace();
  result.score = ScoreTask(world, config.plan, config.args, start);
  result.simulated_seconds = world.data()->time - started;
  result.fault = world.fault();
  result.stopped = world.stopped();
  injector.Finish();
  result.fired_injections = injector.fired();
  return result;
}

}  // namespace mend::sim
