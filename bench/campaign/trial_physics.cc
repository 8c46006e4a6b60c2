#include "bench/campaign/trial_physics.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <memory>

namespace mend::bench {
namespace {

// The numbers mj_step starts from: state, controls, applied forces, mocap, time.
int StateSize(const mjModel* m) {
  return m->nq + m->nv + m->na + m->nu + m->nv + m->nv + 6 * m->nbody + 7 * m->nmocap + 1;
}

// Calls visit(field, count) for each of them, in StateSize's order.
template <typename Visit>
void EachField(const mjModel* m, mjData* d, Visit visit) {
  visit(d->qpos, m->nq);
  visit(d->qvel, m->nv);
  visit(d->act, m->na);
  visit(d->ctrl, m->nu);
  visit(d->qacc_warmstart, m->nv);
  visit(d->qfrc_applied, m->nv);
  visit(d->xfrc_applied, 6 * m->nbody);
  visit(d->mocap_pos, 3 * m->nmocap);
  visit(d->mocap_quat, 4 * m->nmocap);
  visit(&d->time, 1);
}

}  // namespace

sim::StepHook TrialPhysics::NextTrial() {
  trials_.emplace_back();
  const int index = static_cast<int>(trials_.size()) - 1;
  auto count = std::make_shared<long>(0);
  return [this, index, count](sim::World& world) {
    if (++*count % every_ != 0) return;
    Trial& trial = trials_[index];
    if (!trial.model) trial.model.reset(mj_copyModel(nullptr, world.model()));
    EachField(world.model(), world.data(), [&](const double* field, int n) {
      trial.states.insert(trial.states.end(), field, field + n);
    });
  };
}

Elapsed TrialPhysics::MeanStep() const {
  Elapsed total;
  long steps = 0;
  for (const Trial& trial : trials_) {
    if (!trial.model) continue;
    const mjModel* m = trial.model.get();
    mjData* d = mj_makeData(m);
    const int size = StateSize(m);
    const Stopwatch stopwatch;
    for (std::size_t at = 0; at + size <= trial.states.size(); at += size) {
      const double* state = trial.states.data() + at;
      EachField(m, d, [&](double* field, int n) {
        std::copy_n(state, n, field);
        state += n;
      });
      mj_step(m, d);
      ++steps;
    }
    total += stopwatch.Read();
    mj_deleteData(d);
  }
  if (steps == 0) return {};
  return {total.wall_s / steps, total.cpu_s / steps};
}

long TrialPhysics::samples() const {
  long n = 0;
  for (const Trial& trial : trials_) {
    if (trial.model) n += static_cast<long>(trial.states.size()) / StateSize(trial.model.get());
  }
  return n;
}

}  // namespace mend::bench
