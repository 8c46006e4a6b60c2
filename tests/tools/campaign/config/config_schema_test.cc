// Tests for tools/campaign/config/config_schema.cc.
#include "tools/campaign/config/config_schema.h"

#include <gtest/gtest.h>

#include <string>

#include "tools/campaign/config/campaign_config.h"

namespace mend::campaign {
namespace {

TEST(ConfigSchemaTest, DistributionsByKey) {
  CampaignConfig c;
  EXPECT_EQ(DistributionKeys().size(), 27u);
  EXPECT_EQ(DistributionKeys().front(), "rock.x");
  EXPECT_EQ(DistributionKeys().back(), "noise.image_sigma");
  EXPECT_FALSE(GetDistribution(c, "noise.touch_sigma").has_value());
  EXPECT_EQ(GetDistribution(c, "rock.half_y"), Distribution::Fixed(0.025));
  EXPECT_FALSE(GetDistribution(c, "rock.mass").has_value());
  EXPECT_FALSE(GetDistribution(c, "rock.colour").has_value());
  EXPECT_TRUE(SetDistribution(&c, "rock.mass", Distribution::Uniform(3.5, 5)));
  EXPECT_EQ(c.mass, Distribution::Uniform(3.5, 5));
  EXPECT_TRUE(SetDistribution(&c, "potentiometer.finger_left", Distribution::Fixed(1)));
  EXPECT_EQ(c.pot_offset[6], Distribution::Fixed(1));
  EXPECT_TRUE(SetDistribution(&c, "camera.rotation_z", Distribution::Fixed(2)));
  EXPECT_EQ(c.camera_rotation[2], Distribution::Fixed(2));
  EXPECT_FALSE(SetDistribution(&c, "rock.colour", Distribution::Fixed(1)));
}

TEST(ConfigSchemaTest, FieldsKnowTheirPhysicalRanges) {
  ASSERT_NE(FindDistributionField("rock.half_z"), nullptr);
  EXPECT_EQ(FindDistributionField("rock.half_z")->range.Requirement(),
            "a half extent must be in (0, 0.2] m");
  EXPECT_EQ(FindDistributionField("rock.mass")->range.Requirement(),
            "a mass must be in (0, 50] kg");
  EXPECT_TRUE(FindDistributionField("rock.friction")->optional);
  EXPECT_FALSE(FindDistributionField("rock.x")->optional);
  EXPECT_EQ(FindDistributionField("camera.offset_x")->range.Requirement(), "");
  EXPECT_EQ(FindDistributionField("rock"), nullptr);
  EXPECT_EQ(DistributionFields().size(), DistributionKeys().size());
}

}  // namespace
}  // namespace mend::campaign
