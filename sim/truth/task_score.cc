#include "sim/truth/task_score.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "sim/truth/ground_truth.h"

namespace mend::sim {
namespace {

// True when a contact joins a geom of `body_a` and one of `body_b`.
bool InContact(const mjModel* m, const mjData* d, int body_a, int body_b) {
  for (int i = 0; i < d->ncon; ++i) {
    const int b1 = m->geom_bodyid[d->contact[i].geom1];
    const int b2 = m->geom_bodyid[d->contact[i].geom2];
    if ((b1 == body_a && b2 == body_b) || (b1 == body_b && b2 == body_a)) return true;
  }
  return false;
}

std::string Format(const char* format, double a, double b = 0, double c = 0) {
  char text[200];
  std::snprintf(text, sizeof text, format, a, b, c);
  return text;
}

TaskScore ScorePickup(const World& world, int rock, const ObjectStart& start) {
  TaskScore score;
  score.object_position = TrueBodyPosition(world, rock);
  const double rise = score.object_position[2] - start.position[2];
  const bool left = InContact(world.model(), world.data(), rock, world.index().finger_left_body);
  const bool right = InContact(world.model(), world.data(), rock, world.index().finger_right_body);
  score.rise = rise;
  score.held = left && right;
  score.success = rise >= kLiftedHeight && left && right;
  score.verdict = Format("rose %.3f m", rise) +
                  (left && right ? ", held between both fingers" : ", not held by both fingers");
  return score;
}

TaskScore ScoreCollect(const World& world, int rock, const std::string& station_constant) {
  TaskScore score;
  score.object_position = TrueBodyPosition(world, rock);
  const mjModel* m = world.model();
  const std::string station = BodyName(station_constant);
  const int site = mj_name2id(m, mjOBJ_SITE, (station + "_site").c_str());
  const int station_body = mj_name2id(m, mjOBJ_BODY, station.c_str());
  if (site < 0 || station_body < 0) {
    score.verdict = "the scene has no station " + station;
    return score;
  }
  const double* at = world.data()->site_xpos + 3 * site;
  const core::Vec3& p = score.object_position;
  const double off = std::hypot(p[0] - at[0], p[1] - at[1]);
  const double tolerance = m->site_size[3 * site];
  const bool resting = InContact(m, world.data(), rock, station_body);
  const bool released = !InContact(m, world.data(), rock, world.index().finger_left_body) &&
                        !InContact(m, world.data(), rock, world.index().finger_right_body);
  score.station_offset = off;
  score.station_tolerance = tolerance;
  score.resting = resting;
  score.released = released;
  score.success = off <= tolerance && resting && released;
  score.verdict =
      Format("%.1f mm from the station centre (tolerance %.1f mm)", off * 1000, tolerance * 1000) +
      (resting ? ", resting on it" : ", not on it") +
      (released ? ", released" : ", still in the hand");
  return score;
}

}  // namespace

std::string BodyName(const std::string& constant) {
  std::string name = constant;
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return name;
}

TaskScore ScoreTask(const World& world, const std::string& plan,
                    const std::vector<std::string>& args, const ObjectStart& start) {
  const bool pickup = plan == "PICKUP" && args.size() == 1;
  const bool collect = plan == "COLLECT" && args.size() == 2;
  if (!pickup && !collect) return {};
  const int rock = mj_name2id(world.model(), mjOBJ_BODY, BodyName(args[0]).c_str());
  if (rock < 0) return {};
  TaskScore score;
  if (pickup) {
    score = ScorePickup(world, rock, start);
    score.goal = args[0] + " lifted";
  } else {
    score = ScoreCollect(world, rock, args[1]);
    score.goal = args[0] + " on " + args[1];
  }
  score.scored = true;
  return score;
}

}  // namespace mend::sim
