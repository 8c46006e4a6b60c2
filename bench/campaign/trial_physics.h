// A trial's physics at raw mj_step speed: the states some of its steps ended in, recorded by
// its step hook, stepped again afterwards on a scratch mjData of a copy of its model, and timed.
// The cost of a step depends on the state (contacts, the solver's iterations): a trial's own
// states, not a resting arm's, give the cost of the physics it ran.
#ifndef MEND_BENCH_CAMPAIGN_TRIAL_PHYSICS_H_
#define MEND_BENCH_CAMPAIGN_TRIAL_PHYSICS_H_

#include <vector>

#include "bench/campaign/stopwatch.h"
#include "sim/episodes/trial.h"
#include "sim/physics/model_loader.h"

namespace mend::bench {

class TrialPhysics {
 public:
  // Records the state after every `every`-th step.
  explicit TrialPhysics(int every = 4) : every_(every) {}

  // A step hook for the next trial, to be given to it (one per trial, used while this lives).
  sim::StepHook NextTrial();

  // Steps once from each recorded state and returns the mean cost of one mj_step, the state's
  // copy included (a few hundred numbers against some 10 us of step).
  Elapsed MeanStep() const;

  // How many states were recorded.
  long samples() const;

 private:
  struct Trial {
    sim::ModelPtr model;         // a copy of the trial's model, as it was when it ran
    std::vector<double> states;  // StateSize(model) numbers per recorded state
  };
  int every_;
  std::vector<Trial> trials_;
};

}  // namespace mend::bench

#endif  // MEND_BENCH_CAMPAIGN_TRIAL_PHYSICS_H_
