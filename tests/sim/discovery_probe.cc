// TEMPORARY probe (not a test): replays discovery trials and tries test variants.
#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstdlib>

#include "core/actions/fra_tests.h"
#include "recovery/outcome_model_parser.h"
#include "sim/contacts.h"
#include "sim/outcome_discovery.h"

using namespace mend;

namespace {

double NormalForce(const sim::World& w, int geom, int other_body_or_geom, bool body) {
  const mjModel* m = w.model();
  const mjData* d = w.data();
  double total = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    int g1 = c.geom1, g2 = c.geom2;
    bool mine = g1 == geom || g2 == geom;
    int o = g1 == geom ? g2 : g1;
    bool match = body ? m->geom_bodyid[o] == other_body_or_geom : o == other_body_or_geom;
    if (!mine || !match) continue;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    total += f[0];
  }
  return total;
}

class Probe : public core::RecoveryHandler {
 public:
  Probe(const recovery::OutcomeModel& model) : model_(model) {}
  sim::World* world = nullptr;
  core::RecoveryDecision Recover(core::RecoveryContext& context) override {
    const core::TraceNode* node = context.trace.Find(context.failed_node);
    if (node->call.action != "MOVE-HAND-TO-GRASP" || context.replies.empty())
      return core::RecoveryDecision::Abort("x");
    const mjModel* m = world->model();
    const int ground = mj_name2id(m, mjOBJ_GEOM, "ground");
    const int rock = mj_name2id(m, mjOBJ_BODY, "rock1");
    const sim::HandGeoms g = sim::RequireHandGeoms(*world);
    world->Forward();
    std::printf("  at failure: pads-ground N %.1f / %.1f, pads-rock %.1f / %.1f, palm-rock %.1f\n",
                NormalForce(*world, g.pad_left, ground, false),
                NormalForce(*world, g.pad_right, ground, false),
                NormalForce(*world, g.pad_left, rock, true),
                NormalForce(*world, g.pad_right, rock, true),
                NormalForce(*world, g.palm, rock, true));
    const sim::PhysicsSnapshot physics(world);
    const core::WorldModel belief = context.world;
    const core::HandFrame hand = context.world.hand().frame;
    const core::MoaInput input{node->call, context.replies, hand, context.failure};
    const core::ActionRoutines* routines = context.actions.Find("MOVE-HAND-TO-GRASP");
    core::TestReading a = routines->RunInformationTest("TOUCH-TEST", input, context.gatherer,
                                                      &context.world);
    std::printf("  TOUCH-TEST as shipped: %d %s\n", a.value, a.detail.c_str());
    for (double lift : {0.005, 0.01, 0.02}) {
      physics.Restore();
      context.world = belief;
      core::HandFrame up = hand;
      up.position[2] += lift;
      core::PrimitiveReply r1 = context.gatherer.Acquire(core::Primitive::MoveTo(up));
      core::PrimitiveReply r2 = context.gatherer.Acquire(core::Primitive::CloseUntilTouch());
      std::printf("  lift %.0f mm then close: L %.2f R %.2f sep %.1f mm (lift %s)\n", lift * 1000,
                  r2.arm.left_touch, r2.arm.right_touch, r2.arm.finger_separation * 1000,
                  std::string(core::CompletionName(r1.completion)).c_str());
    }
    return core::RecoveryDecision::Abort("probe");
  }
  const recovery::OutcomeModel& model_;
};

}  // namespace

int main(int argc, char** argv) {
  auto knowledge = core::LoadDefaultKnowledge(MEND_TEST_DATA_DIR);
  auto models = recovery::LoadOutcomeModelFiles(
      recovery::DefaultOutcomeModelFiles(MEND_TEST_DATA_DIR), *knowledge.value);
  const recovery::OutcomeModel& model = *models.value->Find("MOVE-HAND-TO-GRASP");
  const uint64_t seed = std::strtoull(argv[1], nullptr, 10);
  for (int a = 2; a < argc; ++a) {
    const int i = std::atoi(argv[a]);
    sim::DiscoverySample s = sim::SampleDiscoveryTrial(seed, i);
    sim::TrialConfig config =
        sim::DiscoveryTrialConfig(s, std::string(MEND_TEST_DATA_DIR) + "/mjcf");
    Probe probe(model);
    std::printf("trial %d (%s)\n", i, s.servo_kind.c_str());
    sim::RunTrial(config, *knowledge.value, probe, {}, {},
                  [&](sim::World* w) { probe.world = w; });
  }
}
