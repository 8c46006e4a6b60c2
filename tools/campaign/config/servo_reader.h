// Reading a campaign config's [servo] section: the background servo noise and the
// [[servo.injection]] entries with their joint offsets, scale and direction, and overrides.
#ifndef MEND_TOOLS_CAMPAIGN_CONFIG_SERVO_READER_H_
#define MEND_TOOLS_CAMPAIGN_CONFIG_SERVO_READER_H_

#include <toml++/toml.h>

#include "tools/campaign/config/campaign_config.h"
#include "tools/campaign/config/config_reader.h"

namespace mend::campaign {

// Reads table `servo` into `config` (servo_probability, servo_sigma, injections), reporting every
// problem to `reader`.
void ReadServo(ConfigReader& reader, const toml::table& servo, CampaignConfig* config);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_CONFIG_SERVO_READER_H_
