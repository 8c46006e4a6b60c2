#include "tools/campaign/trial/true_causes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/actions/grasp_geometry.h"
#include "sim/truth/outcome_labeller.h"

namespace mend::campaign {
namespace {

std::string Bare(const std::string& call) {
  return call.substr(0, call.find('('));
}

double Value(const WorldSample& sample, const std::string& key, double fallback = 0) {
  auto it = sample.values.find(key);
  return it == sample.values.end() ? fallback : it->second;
}

double RockMass(const WorldSample& sample) {
  if (sample.values.count("rock.mass")) return sample.values.at("rock.mass");
  return kRockDensity * 8 * Value(sample, "rock.half_x") * Value(sample, "rock.half_y") *
         Value(sample, "rock.half_z");
}

// The failed action of episode `index` and the node it failed at.
struct FailureAt {
  int node = -1;
  std::string action;
};

FailureAt Failure(const PolicyRun& run, size_t index) {
  const recovery::RecoveryEpisode& episode = run.episodes[index];
  return {episode.failed_node, Bare(episode.failed_action)};
}

const sim::FailureFacts* FactsAt(const PolicyRun& run, int node) {
  for (const sim::FailureFacts& facts : run.failure_facts) {
    if (facts.node == node) return &facts;
  }
  return nullptr;
}

// Rule 1: an injected servo error is a cause of the failure of the node it was injected into;
// when that node did not fail, of the first failure after it (an untriggered error seen
// downstream, e.g. GRASP closing on nothing); and of every later failure its effect persists
// to (sim/truth/failure_witness.h): no MOVETO has completed with the rock out of the hand since
// its node ended (the hand it displaced is where it left it, or holds what it grasped there),
// or its node pushed the rock more than 15 mm and no look at the rock has completed since.
void ServoCauses(const PolicyRun& run, size_t index, std::set<std::string>* causes) {
  const FailureAt at = Failure(run, index);
  const sim::FailureFacts* facts = FactsAt(run, at.node);
  for (const sim::FiredInjection& fired : run.result.fired_injections) {
    bool failed_there = false;
    int first_after = -1;
    for (const recovery::RecoveryEpisode& e : run.episodes) {
      if (e.failed_node == fired.node) failed_there = true;
      if (e.failed_node > fired.node && first_after < 0) first_after = e.failed_node;
    }
    const bool persists =
        facts != nullptr && std::count(facts->witnessed.effects_persist_from.begin(),
                                       facts->witnessed.effects_persist_from.end(), fired.node);
    if (at.node == fired.node || (!failed_there && at.node == first_after) || persists) {
      causes->insert("SERVO-ERROR@" + fired.action);
    }
  }
}

}  // namespace

std::string LocateInaccuracy(const core::ObjectDescriptor& estimate, const sim::GeomShape& rock,
                             double narrow_footprint) {
  const core::ActionTuning tuning;
  const double off =
      std::hypot(estimate.location[0] - rock.centre[0], estimate.location[1] - rock.centre[1]);
  char text[160];
  if (off > kGraspMargin) {
    std::snprintf(text, sizeof text, "centre %.0f mm off horizontally", off * 1000);
    return text;
  }
  const double tips = core::Fingertips(core::GraspFrame(estimate, tuning), tuning)[2];
  const double half_height = rock.HalfExtent({0, 0, 1});
  const double bottom = rock.centre[2] - half_height, top = rock.centre[2] + half_height;
  if (tips < bottom) {
    std::snprintf(text, sizeof text, "fingertips sent %.0f mm below the rock's bottom",
                  (bottom - tips) * 1000);
    return text;
  }
  if (tips > top - sim::kReachPast) {
    std::snprintf(text, sizeof text, "fingertips sent %.0f mm from the rock's top",
                  (top - tips) * 1000);
    return text;
  }
  const double palm = core::GraspFrame(estimate, tuning).position[2] + kPalmAboveGrasp;
  core::ObjectDescriptor right = estimate;  // the estimate the rock itself would give
  right.location = rock.centre;
  right.support_level = bottom;
  const double palm_if_right = core::GraspFrame(right, tuning).position[2] + kPalmAboveGrasp;
  if (palm < top - kMoveToTolerance && palm_if_right >= top - kMoveToTolerance) {
    std::snprintf(text, sizeof text, "the palm sent %.0f mm into the rock's top",
                  (top - palm) * 1000);
    return text;
  }
  const core::Vec3 across = core::HorizontalUnit(estimate.grasp_direction, {0, 1, 0});
  const double extent = 2 * rock.HalfExtent(across);
  if (extent > kOpenHand && narrow_footprint <= kOpenHand) {
    std::snprintf(text, sizeof text, "the rock %.0f mm long across the believed grasp direction",
                  extent * 1000);
    return text;
  }
  return "";
}

std::string WidthInaccuracy(const core::ObjectDescriptor& estimate, double narrow_footprint) {
  const core::ActionTuning tuning;
  if (estimate.width - narrow_footprint <= tuning.in_hand_width_tolerance) return "";
  char text[120];
  std::snprintf(text, sizeof text, "width %.0f mm believed, %.0f mm between the pads",
                estimate.width * 1000, narrow_footprint * 1000);
  return text;
}

std::string CauseKey(const recovery::Explanation& explanation) {
  if (explanation.chain.empty()) return "";
  const recovery::ChainLink& leaf = explanation.chain.back();
  return Bare(leaf.reason) + "@" + Bare(leaf.action);
}

namespace {

// Every rule but 9 for failure `index`, from what happened at and before its node.
std::set<std::string> DirectCauses(const WorldSample& sample, const PolicyRun& run, size_t index) {
  std::set<std::string> causes;
  const FailureAt at = Failure(run, index);
  ServoCauses(run, index, &causes);
  const bool grasping = at.action == "APPROACH" || at.action == "MOVE-HAND-TO-GRASP" ||
                        at.action == "GRASP" || at.action.rfind("SEARCH-", 0) == 0 ||
                        at.action == "MOVE-HAND-TO-GRASP-PERPENDICULAR";
  const bool lifting = at.action == "LIFT" || at.action == "TRANSPORT";
  const sim::FailureFacts* facts = FactsAt(run, at.node);
  // Rule 2: the estimate of the rock the failed action used (MEND's descriptor at the failure,
  // from LOCATE or LOCATE-RELATIVE-TO-HAND), against the rock as the look that made it saw it,
  // beyond what the grasp absorbs, is LOCATION incorrectly provided by that action (its
  // INACCURACY), for the actions that use the location: the grasping ones, LIFT (a grasp off
  // the rock's centre) and LOCATE-RELATIVE-TO-HAND (an approach from a wrong location); for
  // GRASP also a width so much too wide that its IN-HAND check fails on the rock held. (2b) An
  // estimate a search or a bump test made, starting from the last look's, that is off the rock
  // as it was when the failed action began, while the last look's was off too, is that look's
  // INACCURACY.
  const double narrow = 2 * std::min(Value(sample, "rock.half_x"), Value(sample, "rock.half_y"));
  const bool uses_location =
      grasping || at.action == "LIFT" || at.action == "LOCATE-RELATIVE-TO-HAND";
  if (uses_location && facts != nullptr && facts->estimate) {
    const sim::WitnessedFailure& seen = facts->witnessed;
    const std::string& by = facts->estimate->located_by;
    if (by == "LOCATE" || by == "LOCATE-RELATIVE-TO-HAND") {
      if (seen.rock_at_last_look &&
          (!LocateInaccuracy(*facts->estimate, *seen.rock_at_last_look, narrow).empty() ||
           (at.action == "GRASP" && !WidthInaccuracy(*facts->estimate, narrow).empty()))) {
        causes.insert("INACCURACY@" + by);
      }
    } else if (seen.last_look_estimate && seen.rock_at_last_look && seen.rock_at_start) {
      // an estimate a search or a bump test made from the last look's (2b): that look's
      // inaccuracy, when both are off
      core::ObjectDescriptor looked = *facts->estimate;
      looked.location = seen.last_look_estimate->location;
      looked.support_level = seen.last_look_estimate->support_level;
      looked.height = seen.last_look_estimate->height;
      looked.width = seen.last_look_estimate->width;
      if (!LocateInaccuracy(looked, *seen.rock_at_last_look, narrow).empty() &&
          !LocateInaccuracy(*facts->estimate, *seen.rock_at_start, narrow).empty()) {
        causes.insert("INACCURACY@" + seen.last_look_estimate->located_by);
      }
    }
  }
  // Rule 3: a rock whose narrower footprint is wider than the open hand is not GRASPABLE.
  if (grasping && narrow > kOpenHand) causes.insert("GRASPABLE@MOVE-HAND-TO-GRASP");
  // Rule 4: a wedged rock, or one heavier than the arm lifts, is not MOVABLE.
  if (lifting && (sample.wedged || RockMass(sample) > kMaxPayload)) {
    causes.insert("MOVABLE@" + at.action);
  }
  // Rule 5: a rock the grip cannot hold against gravity (2 pads x grip force x friction <
  // weight) slides out of the hand: SLIDE-OUT of the action it slides out in (GRASP, or LIFT or
  // TRANSPORT, which raise it).
  const double friction = Value(sample, "rock.friction", 1.5);
  if ((at.action == "GRASP" || lifting) && 2 * kGripForce * friction < RockMass(sample) * 9.81) {
    causes.insert("SLIDE-OUT@" + at.action);
  }
  // Rule 8: a rock both pads pressed on when the GRASP before completed (the contacts' normal
  // forces), lost on the way up (LIFT or TRANSPORT failing IN-HAND), slid out of the grip:
  // SLIDE-OUT of that action. It catches the marginal grips rule 5's balance passes: the wet
  // rock (friction 0.08, 0.1 kg) that the pads press with 7.2 N each holds 1.15 N against its
  // 0.98 N weight and still slips out of MuJoCo's soft contacts on some lifts.
  const std::string& failure = run.episodes[index].failure;
  const std::array<double, 2>* pads = facts != nullptr && facts->witnessed.grasp_pad_forces
                                          ? &*facts->witnessed.grasp_pad_forces
                                          : nullptr;
  if (lifting && failure.rfind("postcondition IN-HAND", 0) == 0 && pads != nullptr &&
      (*pads)[0] > 0 && (*pads)[1] > 0) {
    causes.insert("SLIDE-OUT@" + at.action);
  }
  // Rule 6: the labeller (sim/truth/outcome_labeller.h) seeing the rock squeezed out of the
  // closing hand to either side (Fig 5.9) at a GRASP failure is a SLIDE-OUT of GRASP.
  if (const sim::TrueOutcome* truth = sim::FindTrueOutcome(run.true_outcomes, at.node)) {
    if (at.action == "GRASP" && truth->label.outcome.rfind("SLIDE-OUT", 0) == 0) {
      causes.insert("SLIDE-OUT@GRASP");
    }
  }
  // Rule 7: the robot beginning to touch the boulder during the failed action's motion is a
  // COLLISION of the failed action; a contact that was already there when it began (and lasted
  // into it or to the failure) is a COLLISION of the action it began in.
  if (facts != nullptr && facts->witnessed.obstacle_contact_began) {
    causes.insert("COLLISION@" + at.action);
  } else if (facts != nullptr && facts->witnessed.obstacle_contact_from >= 0) {
    if (const core::TraceNode* from =
            run.result.trace.Find(facts->witnessed.obstacle_contact_from)) {
      causes.insert("COLLISION@" + from->call.action);
    }
  }
  // Rule 10: a look (LOCATE, LOCATE-RELATIVE-TO-HAND) that did not find the rock while the
  // robot's own body hid at least a tenth of it from one camera (the boom or the hand across the
  // rock, the mast before a camera the head's error moved behind it) failed because the rock was
  // OCCLUDED: a cause no reason of MEND's knowledge names.
  if ((at.action == "LOCATE" || at.action == "LOCATE-RELATIVE-TO-HAND") && facts != nullptr &&
      facts->witnessed.rock_hidden && failure.rfind("completion message NOT-FOUND", 0) == 0 &&
      std::max((*facts->witnessed.rock_hidden)[0], (*facts->witnessed.rock_hidden)[1]) >=
          kOccludedFraction) {
    causes.insert("OCCLUDED@" + at.action);
  }
  return causes;
}

}  // namespace

std::vector<std::string> TrueCauses(const WorldSample& sample, const PolicyRun& run, size_t index) {
  std::set<std::string> causes = DirectCauses(sample, run, index);
  // Rule 9: a LOCATION inaccuracy that caused an earlier failure (rule 2) is a cause of this one
  // while that failure's effect persists (sim/truth/failure_witness.h: since its node ended no
  // MOVETO has completed with the rock out of the hand, or the rock it pushed has not been looked
  // at): the finger a wrong location put against the rock's side still jams the OPEN after it.
  // Persistence is from that node to this failure, so one step carries every such cause.
  const sim::FailureFacts* facts = FactsAt(run, run.episodes[index].failed_node);
  if (facts != nullptr) {
    const std::vector<int>& persist = facts->witnessed.effects_persist_from;
    for (size_t j = 0; j < index; ++j) {
      const int node = run.episodes[j].failed_node;
      if (std::find(persist.begin(), persist.end(), node) == persist.end()) continue;
      for (const std::string& cause : DirectCauses(sample, run, j)) {
        if (cause.rfind("INACCURACY@", 0) == 0) causes.insert(cause);
      }
    }
  }
  return {causes.begin(), causes.end()};
}

}  // namespace mend::campaign
