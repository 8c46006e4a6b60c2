// The names a campaign config knows (sections, joints, policies) and its distributions with the
// ranges their draws must keep to, shared by the parser and the canonical writer.
#ifndef MEND_TOOLS_CAMPAIGN_CONFIG_CONFIG_SCHEMA_H_
#define MEND_TOOLS_CAMPAIGN_CONFIG_CONFIG_SCHEMA_H_

#include <string>
#include <string_view>
#include <vector>

#include "tools/campaign/config/config_reader.h"

namespace mend::campaign {

// waist shoulder boom wrist_roll wrist_pitch hand_roll (sim/physics/robot_index.h order).
const std::vector<std::string>& ArmJointNames();
// The arm joints, then finger_left finger_right.
const std::vector<std::string>& PotChannelNames();

// One distribution of a config: `section`.`name`, and what its draws may be.
struct DistributionField {
  std::string section;
  std::string name;
  ValueRange range;
  bool optional = false;  // may be left out (rock.mass, rock.friction)
  std::string key() const { return section + "." + name; }
};

// Every distribution, in file order (the order of DistributionKeys()).
const std::vector<DistributionField>& DistributionFields();

// The field of dotted `key`, or null.
const DistributionField* FindDistributionField(std::string_view key);

// The range of a probability, [0, 1].
ValueRange ProbabilityRange();

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_CONFIG_CONFIG_SCHEMA_H_
