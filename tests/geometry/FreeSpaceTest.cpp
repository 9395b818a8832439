// Every validity rule of docs/formats.md section 1, at its boundary cases.
#include <itplan/core/Numbers.hpp>
#include "support/Worlds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace itplan::test {
namespace {

using core::kPi;
using geometry::FreeSpace;
using geometry::Pose2;

TEST(FreeSpace, AreaFollowsPaintersOrderAndObstacles) {
  EXPECT_NEAR(FreeSpace(river_world(), truck()).area(), 6000 - 600 - 50, 1e-9);
  EXPECT_NEAR(FreeSpace(river_world(), boat()).area(), 600, 1e-9);
}

TEST(FreeSpace, FootprintTouchingTheShorelineIsValid) {
  const FreeSpace f(river_world(), truck());
  EXPECT_TRUE(f.is_valid({44.0, 30, 0}));        // front edge exactly on x = 45
  EXPECT_FALSE(f.is_valid({44.000001, 30, 0}));  // a micrometre into the water
  EXPECT_TRUE(f.is_valid({56.0, 30, kPi}));      // the other bank, facing back
  const FreeSpace b(river_world(), boat());
  EXPECT_TRUE(b.is_valid({46.5, 30, 0}));  // boat's back edge on the shore
  EXPECT_FALSE(b.is_valid({46.4, 30, 0}));
}

TEST(FreeSpace, FootprintTouchingAnObstacleIsInvalid) {
  const FreeSpace f(river_world(), truck());
  EXPECT_FALSE(f.is_valid({19.0, 25, 0}));  // front edge on the obstacle's side
  EXPECT_TRUE(f.is_valid({18.99, 25, 0}));
  EXPECT_FALSE(f.is_valid({22.5, 25, 0}));  // inside it
}

TEST(FreeSpace, RotatedBoxNearTheShore) {
  const FreeSpace f(river_world(), truck());
  const double reach = (1.0 + 0.5) * std::cos(kPi / 4);  // half extent along x at 45 degrees
  EXPECT_TRUE(f.is_valid({45 - reach - 1e-3, 30, kPi / 4}));
  EXPECT_FALSE(f.is_valid({45 - reach + 1e-3, 30, kPi / 4}));
  EXPECT_TRUE(f.is_valid({45 - reach + 1e-3, 30, 0}));  // the same place, heading along x
  // An angle far from a right angle: the footprint's corner reaches farthest.
  const double a = 0.3, corner = std::cos(a) * 1.0 + std::sin(a) * 0.5;
  EXPECT_TRUE(f.is_valid({45 - corner - 1e-6, 30, a}));
  EXPECT_FALSE(f.is_valid({45 - corner + 1e-6, 30, a}));
  EXPECT_FALSE(f.is_valid({45 - corner + 1e-6, 30, -a}));
}

TEST(FreeSpace, CircleNearAnObstacleCorner) {
  const FreeSpace f(river_world(), buoy(1.0));
  // Its bounding box overlaps the obstacle, the circle does not (distance 1.06 > 1).
  EXPECT_TRUE(f.is_valid({25.75, 30.75, 0}));
  EXPECT_FALSE(f.is_valid({25.6, 30.6, 0}));  // distance 0.85
  EXPECT_FALSE(f.is_valid({26.0, 25.0, 0}));  // touching the side x = 25
  EXPECT_TRUE(f.is_valid({26.01, 25.0, 0}));
}

TEST(FreeSpace, CircleTouchingTheBoundsIsValid) {
  const FreeSpace f(river_world(), buoy(1.0));
  EXPECT_TRUE(f.is_valid({1.0, 10, 0}));
  EXPECT_FALSE(f.is_valid({0.99, 10, 0}));
  EXPECT_TRUE(f.is_valid({1.0, 1.0, 0}));  // in the corner, touching both sides
  EXPECT_FALSE(f.is_valid({99.5, 59.5, 0}));
}

TEST(FreeSpace, FootprintCrossingTheBoundsIsInvalid) {
  const FreeSpace f(river_world(), truck());
  EXPECT_FALSE(f.is_valid({0.5, 10, 0}));
  EXPECT_TRUE(f.is_valid({1.0, 10, 0}));
  EXPECT_FALSE(f.is_valid({0.9, 10, kPi / 3}));  // reaches 1 cos 60 + 0.5 sin 60 = 0.933 back
  EXPECT_TRUE(f.is_valid({0.95, 10, kPi / 3}));
  EXPECT_FALSE(f.is_valid({-50, 10, 0}));
  EXPECT_EQ(f.explain({0.5, 10, 0}), "the footprint crosses the world bounds");
}

TEST(FreeSpace, ObstacleInsideTheFootprintIsFound) {
  auto w = river_world();
  w.obstacles.push_back({{{9.9, 9.9}, {10.1, 9.9}, {10.1, 10.1}, {9.9, 10.1}}});  // smaller than the truck
  const FreeSpace f(w, truck());
  EXPECT_FALSE(f.is_valid({10, 10, 0.4}));
  EXPECT_EQ(f.explain({10, 10, 0.4}), "the footprint touches obstacle 1");
  EXPECT_TRUE(f.is_valid({12, 10, 0}));
}

TEST(FreeSpace, IslandPaintedOverWaterIsLand) {
  auto w = river_world();
  w.terrain.push_back({"land", {{48, 40}, {52, 40}, {52, 50}, {48, 50}}, {}});  // an island in the river
  const FreeSpace truck_space(w, truck());
  const FreeSpace boat_space(w, boat());
  EXPECT_TRUE(truck_space.is_valid({50, 45, kPi / 2}));
  EXPECT_FALSE(boat_space.is_valid({50, 45, kPi / 2}));
  EXPECT_TRUE(boat_space.is_valid({50, 30, kPi / 2}));
  EXPECT_NEAR(boat_space.area(), 600 - 40, 1e-9);
  EXPECT_NE(boat_space.explain({50, 45, 0}).find("terrain 'land'"), std::string::npos);
}

TEST(FreeSpace, HoleInARegionShowsWhatLiesBeneath) {
  auto w = river_world();
  w.terrain[0].holes.push_back({{48, 10}, {52, 10}, {52, 20}, {48, 20}});
  const FreeSpace boat_space(w, boat());
  EXPECT_FALSE(boat_space.is_valid({50, 15, kPi / 2}));
  EXPECT_TRUE(FreeSpace(w, truck()).is_valid({50, 15, kPi / 2}));
}

TEST(FreeSpace, BoundaryBetweenTwoAllowedKindsIsNoObstacle) {
  auto w = river_world();
  w.terrain.push_back({"sand", {{5, 5}, {15, 5}, {15, 15}, {5, 15}}, {}});
  auto all_terrain = truck();
  all_terrain.terrain = {"land", "sand"};
  EXPECT_TRUE(FreeSpace(w, all_terrain).is_valid({15, 10, 0.3}));  // straddles land and sand
  EXPECT_FALSE(FreeSpace(w, truck()).is_valid({15, 10, 0.3}));
  EXPECT_NE(FreeSpace(w, truck()).explain({15, 10, 0.3}).find("reaches onto terrain 'sand'"), std::string::npos);
}

TEST(FreeSpace, ConvexPolygonFootprint) {
  geometry::AgentType arrow{"arrow", {"land"}, geometry::PolygonFootprint{{{1, 0}, {-1, -1}, {-1, 1}}}, 1, 1};
  const FreeSpace f(river_world(), arrow);
  EXPECT_TRUE(f.is_valid({44, 30, 0}));  // the tip touches the water
  EXPECT_FALSE(f.is_valid({44.01, 30, 0}));
  EXPECT_TRUE(f.is_valid({44, 30, kPi}));  // turned round, the flat back touches it
  EXPECT_FALSE(f.is_valid({44.01, 30, kPi}));
  // Clockwise input is the same shape.
  arrow.footprint = geometry::PolygonFootprint{{{1, 0}, {-1, 1}, {-1, -1}}};
  EXPECT_TRUE(FreeSpace(river_world(), arrow).is_valid({44, 30, 0}));
}

TEST(FreeSpace, NonFinitePosesAreInvalid) {
  const FreeSpace f(river_world(), truck());
  EXPECT_FALSE(f.is_valid({std::nan(""), 30, 0}));
  EXPECT_FALSE(f.is_valid({10, 30, INFINITY}));
  EXPECT_EQ(f.explain({std::nan(""), 30, 0}), "the pose is not finite");
}

TEST(FreeSpace, ExplainIsEmptyForValidPoses) {
  const FreeSpace f(river_world(), truck());
  EXPECT_EQ(f.explain({10, 30, 0}), "");
  EXPECT_EQ(f.explain({50, 30, 0}),
            "it stands on terrain 'water', where agent type 'truck' may not go (allowed: land)");
}

TEST(FreeSpace, TypeWithoutFreeAreaHasNoValidPose) {
  auto w = river_world();
  w.terrain.clear();
  const FreeSpace f(w, boat());
  EXPECT_EQ(f.area(), 0.0);
  EXPECT_FALSE(f.is_valid({50, 30, 0}));
  core::Rng rng(1);
  EXPECT_FALSE(f.sample_point(rng));
  EXPECT_FALSE(f.sample_valid_pose(rng));
}

}  // namespace
}  // namespace itplan::test

namespace itplan::test {
namespace {

TEST(FreeSpace, RefusesMalformedInputInsteadOfHandingItToCgal) {
  auto w = river_world();
  w.obstacles.push_back({{{0, 0}, {2, 0}, {0, 2}, {2, 2}}});
  EXPECT_THROW(geometry::FreeSpace(w, truck()), InputError);
  auto concave = truck();
  concave.footprint = geometry::PolygonFootprint{{{0, 0}, {2, 0}, {1, 0.5}, {2, 1}, {0, 1}}};
  EXPECT_THROW(geometry::FreeSpace(river_world(), concave), InputError);
  auto inverted = river_world();
  inverted.bounds = {10, 0, 0, 10};
  EXPECT_THROW(geometry::FreeSpace(inverted, truck()), InputError);
}

}  // namespace
}  // namespace itplan::test
