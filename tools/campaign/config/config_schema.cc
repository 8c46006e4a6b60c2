#include "tools/campaign/config/config_schema.h"

#include <algorithm>

namespace mend::campaign {
namespace {

// A distribution's place in a config: a plain one or an optional one.
struct Slot {
  Distribution* plain = nullptr;
  std::optional<Distribution>* optional = nullptr;
  Slot(Distribution* d) : plain(d) {}                    // NOLINT: implicit on purpose
  Slot(std::optional<Distribution>* d) : optional(d) {}  // NOLINT
};

// The slots of `config` in DistributionFields() order.
std::vector<Slot> Slots(CampaignConfig& c) {
  std::vector<Slot> slots = {&c.rock_x, &c.rock_y, &c.rock_yaw, &c.half_x,
                             &c.half_y, &c.half_z, &c.mass,     &c.friction};
  for (Distribution& d : c.camera_offset) slots.emplace_back(&d);
  for (Distribution& d : c.camera_rotation) slots.emplace_back(&d);
  for (Distribution& d : c.pot_offset) slots.emplace_back(&d);
  slots.emplace_back(&c.clutter_x);
  slots.emplace_back(&c.clutter_y);
  slots.emplace_back(&c.touch_sigma);
  slots.emplace_back(&c.station_survey_sigma);
  slots.emplace_back(&c.image_sigma);
  return slots;
}

std::vector<DistributionField> MakeFields() {
  const ValueRange any;
  const ValueRange half{0, 0.2, true, "a half extent", "m"};
  std::vector<DistributionField> fields = {
      {"rock", "x", any},
      {"rock", "y", any},
      {"rock", "yaw", any},
      {"rock", "half_x", half},
      {"rock", "half_y", half},
      {"rock", "half_z", half},
      {"rock", "mass", {0, 50, true, "a mass", "kg"}, true},
      {"rock", "friction", {0, 5, true, "a friction coefficient", ""}, true},
  };
  for (const char* name :
       {"offset_x", "offset_y", "offset_z", "rotation_x", "rotation_y", "rotation_z"}) {
    fields.push_back({"camera", name, any});
  }
  for (const std::string& name : PotChannelNames()) fields.push_back({"potentiometer", name, any});
  fields.push_back({"clutter", "x", any});
  fields.push_back({"clutter", "y", any});
  fields.push_back({"noise", "touch_sigma", {0, 5, false, "a noise level", "N"}, true});
  fields.push_back({"noise", "station_survey_sigma", {0, 0.1, false, "a survey error", "m"}, true});
  fields.push_back({"noise", "image_sigma", {0, 64, false, "a noise level", "grey levels"}, true});
  return fields;
}

int FieldIndex(std::string_view key) {
  const std::vector<DistributionField>& fields = DistributionFields();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i].key() == key) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

const std::vector<std::string>& ArmJointNames() {
  static const std::vector<std::string> names = {"waist",      "shoulder",    "boom",
                                                 "wrist_roll", "wrist_pitch", "hand_roll"};
  return names;
}

const std::vector<std::string>& PotChannelNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all = ArmJointNames();
    all.push_back("finger_left");
    all.push_back("finger_right");
    return all;
  }();
  return names;
}

const std::vector<DistributionField>& DistributionFields() {
  static const std::vector<DistributionField> fields = MakeFields();
  return fields;
}

const DistributionField* FindDistributionField(std::string_view key) {
  const int i = FieldIndex(key);
  return i < 0 ? nullptr : &DistributionFields()[i];
}

ValueRange ProbabilityRange() {
  return {0, 1, false, "a probability", ""};
}

const std::vector<std::string>& DistributionKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> all;
    for (const DistributionField& field : DistributionFields()) all.push_back(field.key());
    return all;
  }();
  return keys;
}

std::optional<Distribution> GetDistribution(const CampaignConfig& config, std::string_view key) {
  const int i = FieldIndex(key);
  if (i < 0) return std::nullopt;
  const Slot slot = Slots(const_cast<CampaignConfig&>(config))[i];
  if (slot.plain != nullptr) return *slot.plain;
  return *slot.optional;
}

bool SetDistribution(CampaignConfig* config, std::string_view key, const Distribution& value) {
  const int i = FieldIndex(key);
  if (i < 0) return false;
  const Slot slot = Slots(*config)[i];
  if (slot.plain != nullptr) {
    *slot.plain = value;
  } else {
    *slot.optional = value;
  }
  return true;
}

}  // namespace mend::campaign
