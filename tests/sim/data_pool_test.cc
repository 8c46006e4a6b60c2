// Tests for sim/physics/data_pool.cc: a pooled mjData is in the state of a new one, is reused
// only for a model of the same sizes, and a trial on reused data (its stack full of NaNs) is
// the trial on new data, step for step.
#include "sim/physics/data_pool.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstdint>
#include <cstring>
#include <functional>
#include <thread>
#include <vector>

#include "core/exec/recovery_handler.h"
#include "sim/episodes/trial.h"
#include "sim/physics/model_loader.h"
#include "sim/physics/mujoco_errors.h"
#include "tests/sim/test_scenes.h"

namespace mend::sim {
namespace {

// The header fields an mjData's computation can see, and its whole buffer, equal.
void ExpectSameState(const mjData* a, const mjData* b) {
  ASSERT_EQ(a->nbuffer, b->nbuffer);
  ASSERT_EQ(a->nstack, b->nstack);
  EXPECT_EQ(a->pstack, b->pstack);
  EXPECT_EQ(a->maxuse_stack, b->maxuse_stack);
  EXPECT_EQ(a->maxuse_con, b->maxuse_con);
  EXPECT_EQ(a->maxuse_efc, b->maxuse_efc);
  for (int i = 0; i < mjNWARNING; ++i) {
    EXPECT_EQ(a->warning[i].number, b->warning[i].number);
    EXPECT_EQ(a->warning[i].lastinfo, b->warning[i].lastinfo);
  }
  for (int i = 0; i < mjNTIMER; ++i) EXPECT_EQ(a->timer[i].number, b->timer[i].number);
  EXPECT_EQ(a->solver_iter, b->solver_iter);
  EXPECT_EQ(a->solver_nnz, b->solver_nnz);
  EXPECT_EQ(a->ne, b->ne);
  EXPECT_EQ(a->nf, b->nf);
  EXPECT_EQ(a->nefc, b->nefc);
  EXPECT_EQ(a->ncon, b->ncon);
  EXPECT_EQ(a->time, b->time);
  EXPECT_EQ(a->energy[0], b->energy[0]);
  EXPECT_EQ(a->energy[1], b->energy[1]);
  EXPECT_EQ(std::memcmp(a->buffer, b->buffer, a->nbuffer), 0) << "the buffers differ";
}

// Runs `body` on a new thread: its pool starts empty.
void OnNewThread(const std::function<void()>& body) {
  std::thread thread(body);
  thread.join();
}

TEST(DataPoolTest, AReusedMjDataIsInTheStateOfANewOne) {
  InstallMujocoHandlers();
  const ModelPtr model = LoadModel(testing::MjcfPath("pickup.xml"));
  OnNewThread([&] {
    const mjData* used = nullptr;
    {
      PooledData data = MakePooledData(model.get());
      used = data.get();
      for (int i = 0; i < model->nu; ++i) data->ctrl[i] = 0.3;
      data->qvel[0] = 0.5;
      for (int i = 0; i < 300; ++i) mj_step(model.get(), data.get());
      ASSERT_GT(data->time, 0.5);
      ASSERT_GT(data->ncon, 0);
    }
    EXPECT_EQ(PooledDataCount(), 1);
    const PooledData reused = MakePooledData(model.get());
    EXPECT_EQ(reused.get(), used);
    EXPECT_EQ(PooledDataCount(), 0);
    mjData* fresh = mj_makeData(model.get());
    ExpectSameState(reused.get(), fresh);
    mj_deleteData(fresh);
  });
}

// The outputs of mj_kinematics, mj_comPos and mj_camlight equal.
void ExpectSameKinematics(const mjModel* m, const mjData* a, const mjData* b) {
  const auto same = [](const double* x, const double* y, int n) {
    return std::memcmp(x, y, sizeof(double) * n) == 0;
  };
  EXPECT_TRUE(same(a->xpos, b->xpos, 3 * m->nbody));
  EXPECT_TRUE(same(a->xquat, b->xquat, 4 * m->nbody));
  EXPECT_TRUE(same(a->xmat, b->xmat, 9 * m->nbody));
  EXPECT_TRUE(same(a->xipos, b->xipos, 3 * m->nbody));
  EXPECT_TRUE(same(a->ximat, b->ximat, 9 * m->nbody));
  EXPECT_TRUE(same(a->xanchor, b->xanchor, 3 * m->njnt));
  EXPECT_TRUE(same(a->xaxis, b->xaxis, 3 * m->njnt));
  EXPECT_TRUE(same(a->geom_xpos, b->geom_xpos, 3 * m->ngeom));
  EXPECT_TRUE(same(a->geom_xmat, b->geom_xmat, 9 * m->ngeom));
  EXPECT_TRUE(same(a->site_xpos, b->site_xpos, 3 * m->nsite));
  EXPECT_TRUE(same(a->site_xmat, b->site_xmat, 9 * m->nsite));
  EXPECT_TRUE(same(a->cam_xpos, b->cam_xpos, 3 * m->ncam));
  EXPECT_TRUE(same(a->cam_xmat, b->cam_xmat, 9 * m->ncam));
  EXPECT_TRUE(same(a->light_xpos, b->light_xpos, 3 * m->nlight));
  EXPECT_TRUE(same(a->light_xdir, b->light_xdir, 3 * m->nlight));
  EXPECT_TRUE(same(a->subtree_com, b->subtree_com, 3 * m->nbody));
  EXPECT_TRUE(same(a->cinert, b->cinert, 10 * m->nbody));
  EXPECT_TRUE(same(a->cdof, b->cdof, 6 * m->nv));
}

TEST(DataPoolTest, KinematicsOnATakenMjDataAreThoseOfAResetOne) {
  InstallMujocoHandlers();
  const ModelPtr model = LoadModel(testing::MjcfPath("pickup.xml"));
  OnNewThread([&] {
    {
      PooledData data = MakePooledData(model.get());
      for (int i = 0; i < model->nu; ++i) data->ctrl[i] = -0.4;
      for (int i = 0; i < 300; ++i) mj_step(model.get(), data.get());
    }
    const PooledData taken = TakePooledData(model.get());  // as the steps left it
    ASSERT_GT(taken->time, 0.5);
    mjData* fresh = mj_makeData(model.get());
    for (mjData* d : {taken.get(), fresh}) {
      ResetKinematicInputs(model.get(), d);
      d->qpos[model->jnt_qposadr[1]] = 0.3;  // a pose of the caller's
      mj_kinematics(model.get(), d);
      mj_comPos(model.get(), d);
      mj_camlight(model.get(), d);
    }
    ExpectSameKinematics(model.get(), taken.get(), fresh);
    mj_deleteData(fresh);
  });
}

TEST(DataPoolTest, AnotherModelOfOtherSizesGetsItsOwnMjData) {
  InstallMujocoHandlers();
  const ModelPtr pickup = LoadModel(testing::MjcfPath("pickup.xml"));
  const ModelPtr clutter = LoadModel(testing::MjcfPath("clutter.xml"));  // one body more
  const ModelPtr copy(mj_copyModel(nullptr, pickup.get()));
  OnNewThread([&] {
    const mjData* kept = MakePooledData(pickup.get()).get();  // dropped at once: spare
    const PooledData for_clutter = MakePooledData(clutter.get());
    EXPECT_NE(for_clutter.get(), kept);
    EXPECT_EQ(PooledDataCount(), 1);
    const PooledData for_copy = MakePooledData(copy.get());  // a trial's copy of the scene
    EXPECT_EQ(for_copy.get(), kept);
    EXPECT_EQ(PooledDataCount(), 0);
  });
}

TEST(DataPoolTest, TheSpareMjDataAreFreedWithTheirThread) {
  InstallMujocoHandlers();
  const ModelPtr model = LoadModel(testing::MjcfPath("pickup.xml"));
  const int here = PooledDataCount();
  int spare = -1;
  OnNewThread([&] {
    std::vector<PooledData> held;
    for (int i = 0; i < 20; ++i) held.push_back(MakePooledData(model.get()));
    held.clear();
    spare = PooledDataCount();
  });
  EXPECT_EQ(spare, 8);  // at most eight kept; the others deleted (and these at thread end)
  EXPECT_EQ(PooledDataCount(), here);  // the worker's pool was its own
}

// A trial's physics, step by step: a hash of qpos and qvel after every step, and its result.
struct TrialPrint {
  uint64_t steps_hash = 1469598103934665603ull;
  long steps = 0;
  double simulated_seconds = 0;
  std::string verdict;
  std::string report;
};

void Mix(uint64_t* hash, const double* values, int n) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(values);
  for (std::size_t i = 0; i < n * sizeof(double); ++i)
    *hash = (*hash ^ bytes[i]) * 1099511628211ull;
}

class PooledTrialTest : public ::testing::Test {
 protected:
  static TrialConfig Config(const std::string& scene, uint64_t seed) {
    TrialConfig config;
    config.scene = testing::MjcfPath(scene);
    config.plan = "PICKUP";
    config.args = {"ROCK1"};
    config.seed = seed;
    config.arm_errors.servo_probability = 1;
    config.arm_errors.servo_sigma = {0.004, 0.004, 0.004, 0.01, 0.01, 0.01};
    if (scene == "clutter.xml") config.obstacle_position = std::array<double, 2>{0.45, -0.28};
    return config;
  }

  static TrialPrint Run(const TrialConfig& config) {
    TrialPrint print;
    core::AbortRecoveryHandler recovery;
    const StepHook hook = [&](World& world) {
      Mix(&print.steps_hash, world.data()->qpos, world.model()->nq);
      Mix(&print.steps_hash, world.data()->qvel, world.model()->nv);
      ++print.steps;
    };
    const TrialResult result = RunTrial(config, testing::ShippedKnowledge(), recovery, {}, hook);
    print.simulated_seconds = result.simulated_seconds;
    print.verdict = result.score.verdict;
    print.report = result.run.report;
    return print;
  }

  // Fills the stacks of this thread's spare mjData with NaNs (all bits set): those of either
  // scene's sizes, and new ones where there are fewer.
  static void PoisonSpareStacks() {
    for (const char* scene : {"pickup.xml", "clutter.xml"}) {
      const ModelPtr model = LoadModel(testing::MjcfPath(scene));
      std::vector<PooledData> spare;
      for (int i = PooledDataCount(); i > 0; --i) spare.push_back(MakePooledData(model.get()));
      for (const PooledData& data : spare) {
        std::memset(data->stack, 0xff, sizeof(mjtNum) * data->nstack);
      }
    }
  }
};

TEST_F(PooledTrialTest, ATrialOnReusedMjDataIsTheTrialOnNewOnes) {
  InstallMujocoHandlers();
  const std::vector<TrialConfig> trials = {Config("pickup.xml", 1), Config("pickup.xml", 2),
                                           Config("clutter.xml", 3), Config("pickup.xml", 4)};
  // each alone on a new thread: its pool is empty, every mjData new
  std::vector<TrialPrint> alone;
  for (const TrialConfig& config : trials) {
    OnNewThread([&] { alone.push_back(Run(config)); });
  }
  // all on this thread, twice, in reverse: from the second on, on the spares of the others
  for (int round = 0; round < 2; ++round) {
    for (int k = static_cast<int>(trials.size()) - 1; k >= 0; --k) {
      PoisonSpareStacks();
      const TrialPrint reused = Run(trials[k]);
      SCOPED_TRACE("trial " + std::to_string(k) + ", round " + std::to_string(round));
      EXPECT_GT(reused.steps, 1000);
      EXPECT_EQ(reused.steps, alone[k].steps);
      EXPECT_EQ(reused.steps_hash, alone[k].steps_hash);
      EXPECT_EQ(reused.simulated_seconds, alone[k].simulated_seconds);
      EXPECT_EQ(reused.verdict, alone[k].verdict);
      EXPECT_EQ(reused.report, alone[k].report);
    }
  }
  EXPECT_GT(PooledDataCount(), 0);
}

}  // namespace
}  // namespace mend::sim
