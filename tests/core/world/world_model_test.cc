// Tests for core/world/world_model.cc.
#include "core/world/world_model.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace mend::core {
namespace {

WorldModel WithStation() {
  WorldModel world;
  StationDescriptor station;
  station.name = "STATION1";
  station.location = {0.3, 0.3, 0.05};
  station.tolerance_limit = 0.03;
  world.AddStation(station);
  return world;
}

LocateResult Seen(Vec3 at) {
  LocateResult found;
  found.location = at;
  found.width = 0.04;
  found.height = 0.04;
  return found;
}

TEST(WorldModelTest, LocateCreatesADescriptorOnTheGround) {
  WorldModel world;
  EXPECT_EQ(world.FindObject("ROCK1"), nullptr);
  world.RecordLocation("ROCK1", Seen({0.5, 0, 0.02}), "LOCATE");
  const ObjectDescriptor& rock = *world.FindObject("ROCK1");
  EXPECT_TRUE(rock.located);
  EXPECT_EQ(rock.located_by, "LOCATE");
  EXPECT_EQ(rock.abstract_location(), AbstractLocation::OnGround());
  EXPECT_DOUBLE_EQ(rock.width, 0.04);
}

TEST(WorldModelTest, GraspStateAndAbstractLocationChangeTogether) {
  WorldModel world = WithStation();
  world.RecordLocation("ROCK1", Seen({0.5, 0, 0.02}), "LOCATE");
  world.SetAbstractLocation("ROCK1", AbstractLocation::TouchingHand());
  EXPECT_EQ(world.hand().grasp_state(), GraspState::kTouching);
  world.SetAbstractLocation("ROCK1", AbstractLocation::InHand());
  EXPECT_EQ(world.hand().grasp_state(), GraspState::kHolding);
  EXPECT_EQ(world.hand().grasp_object(), "ROCK1");
  EXPECT_TRUE(world.IsConsistent());
  world.SetAbstractLocation("ROCK1", AbstractLocation::At("STATION1"));
  EXPECT_EQ(world.hand().grasp_state(), GraspState::kEmpty);
  EXPECT_EQ(world.FindStation("STATION1")->occupant(), "ROCK1");
  EXPECT_TRUE(world.IsConsistent());
  // picking it up again frees the station
  world.SetAbstractLocation("ROCK1", AbstractLocation::InHand());
  EXPECT_FALSE(world.FindStation("STATION1")->occupied());
  EXPECT_TRUE(world.IsConsistent());
}

TEST(WorldModelTest, ADisplacedObjectBecomesUnknown) {
  WorldModel world = WithStation();
  world.SetAbstractLocation("ROCK1", AbstractLocation::InHand());
  world.SetAbstractLocation("ROCK2", AbstractLocation::InHand());
  EXPECT_EQ(world.FindObject("ROCK1")->abstract_location().kind, PlaceKind::kUnknown);
  EXPECT_EQ(world.hand().grasp_object(), "ROCK2");
  world.SetAbstractLocation("ROCK3", AbstractLocation::At("STATION1"));
  world.SetAbstractLocation("ROCK2", AbstractLocation::At("STATION1"));
  EXPECT_EQ(world.FindObject("ROCK3")->abstract_location().kind, PlaceKind::kUnknown);
  EXPECT_EQ(world.FindStation("STATION1")->occupant(), "ROCK2");
  EXPECT_EQ(world.hand().grasp_state(), GraspState::kEmpty);
  EXPECT_TRUE(world.IsConsistent());
}

TEST(WorldModelTest, UnknownStationIsAnError) {
  WorldModel world;
  EXPECT_THROW(world.SetAbstractLocation("ROCK1", AbstractLocation::At("NOWHERE")),
               std::invalid_argument);
}

TEST(WorldModelTest, AHeldObjectIsWhereTheHandIs) {
  WorldModel world;
  world.RecordLocation("ROCK1", Seen({0.5, 0, 0.02}), "LOCATE");
  ArmFeedback feedback;
  feedback.hand.position = {0.1, 0.2, 0.3};
  feedback.finger_separation = 0.04;
  feedback.left_touch = 5;
  world.UpdateHand(feedback);
  EXPECT_EQ(world.ObjectLocation("ROCK1"), (Vec3{0.5, 0, 0.02}));
  world.SetAbstractLocation("ROCK1", AbstractLocation::InHand());
  EXPECT_EQ(world.ObjectLocation("ROCK1"), (Vec3{0.1, 0.2, 0.3}));
  EXPECT_DOUBLE_EQ(world.hand().finger_separation, 0.04);
  EXPECT_DOUBLE_EQ(world.hand().left_touch, 5);
}

TEST(WorldModelTest, ResetForgetsEverything) {
  WorldModel world = WithStation();
  world.SetAbstractLocation("ROCK1", AbstractLocation::InHand());
  world.Reset();
  EXPECT_TRUE(world.objects().empty());
  EXPECT_TRUE(world.stations().empty());
  EXPECT_EQ(world.hand().grasp_state(), GraspState::kEmpty);
  EXPECT_EQ(ToString(AbstractLocation::At("S")), "AT(S)");
}

}  // namespace
}  // namespace mend::core
