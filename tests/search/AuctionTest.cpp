// The auction (search/Auction.hpp) on a hand-made roadmap: a truck layer and
// a boat layer, each a line of poses 10 s apart, joined at a hand-off. The
// earliest finish wins, whether the robot is near or far; a receiver's bid
// waits until the hand-off place is free of the motions already scheduled.
#include <itplan/search/Auction.hpp>

#include <gtest/gtest.h>

namespace itplan::test {
namespace {

using graph::VertexId;

// Poses 0..4 on layer 0 (x = 0, 10, .. 40) and 5..9 on layer 1, joined by
// valid motions of 10 s; the hand-off between 4 and 5.
graph::Roadmap two_lines() {
  graph::Roadmap r;
  for (int layer = 0; layer < 2; ++layer)
    for (int i = 0; i < 5; ++i) {
      graph::VertexData d;
      d.layer = layer;
      d.pose = {10.0 * (layer * 4 + i), 0.0, 0.0};
      r.add_vertex(d);
    }
  for (int layer = 0; layer < 2; ++layer)
    for (VertexId i = 0; i < 4; ++i) {
      const VertexId a = 5 * layer + i;
      r.set_verdict(r.add_motion(a, a + 1, 10.0), graph::Verdict::valid);
    }
  return r;
}

// A truck carries from 0 to 4 (40 s), hands over (5 s), a boat from 5 to 9 (40 s).
std::vector<search::Subtask> flow() {
  search::Subtask truck{.type = 0, .vertices = {0, 1, 2, 3, 4}, .duration = 40.0};
  truck.handoff = search::Handoff{0, 0, 5.0};
  search::Subtask boat{.type = 1, .vertices = {5, 6, 7, 8, 9}, .duration = 40.0};
  return {truck, boat};
}

struct Auctioned {
  search::AuctionOutcome outcome;
  std::vector<search::Subtask> subtasks;
};

Auctioned auction(search::Fleet fleet) {
  graph::Roadmap r = two_lines();
  const std::vector<geometry::FreeSpace> none;
  graph::EdgeValidator validator(none, 0.1);
  Auctioned a{{}, flow()};
  a.outcome = search::run_auction(r, a.subtasks, fleet, validator, graph::SearchAlgorithm::astar);
  return a;
}

search::Fleet fleet_of(std::vector<VertexId> at, std::vector<double> free_at) {
  search::Fleet f;
  f.type = {0, 1, 1};
  f.at = std::move(at);
  f.free_at = std::move(free_at);
  f.speed = {1.0, 1.0, 1.0};
  return f;
}

TEST(Auction, TheBoatThatFinishesFirstWinsNearOrFar) {
  // Boat 1 waits at the hand-off but is busy until 100 s; boat 2 is 40 s away and free.
  const Auctioned a = auction(fleet_of({0, 5, 9}, {0.0, 100.0, 0.0}));
  ASSERT_TRUE(a.outcome.staffed);
  EXPECT_EQ(a.subtasks[0].robot, 0);
  EXPECT_EQ(a.subtasks[1].robot, 2);
  EXPECT_DOUBLE_EQ(a.outcome.finish, 40.0 + 5.0 + 40.0);  // boat 2 is there by 40 s
  // Both free: the nearer one, arriving as early, wins on its shorter drive.
  const Auctioned b = auction(fleet_of({0, 5, 9}, {0.0, 0.0, 0.0}));
  EXPECT_EQ(b.subtasks[1].robot, 1);
  EXPECT_DOUBLE_EQ(b.outcome.finish, 85.0);
}

TEST(Auction, ASubtaskWithACarrierTakesOnlyThatRobotAndAReservedRobotNoOther) {
  // Boat 2, far and later, is the one the payload is on: it alone may carry it.
  graph::Roadmap r = two_lines();
  const std::vector<geometry::FreeSpace> none;
  graph::EdgeValidator validator(none, 0.1);
  std::vector<search::Subtask> subtasks = flow();
  subtasks[1].carrier = 2;
  search::Fleet f = fleet_of({0, 5, 9}, {0.0, 0.0, 0.0});
  ASSERT_TRUE(search::run_auction(r, subtasks, f, validator, graph::SearchAlgorithm::astar).staffed);
  EXPECT_EQ(subtasks[1].robot, 2);
  // Reserved, boat 1 (the nearer) bids on no subtask but its own: boat 2 wins.
  search::Fleet g = fleet_of({0, 5, 9}, {0.0, 0.0, 0.0});
  g.reserved = {0, 1, 0};
  const Auctioned a = auction(g);
  ASSERT_TRUE(a.outcome.staffed);
  EXPECT_EQ(a.subtasks[1].robot, 2);
  // Its carrier excluded, the subtask cannot be staffed.
  std::vector<search::Subtask> pinned = flow();
  pinned[1].carrier = 1;
  search::Fleet h = fleet_of({0, 5, 9}, {0.0, 0.0, 0.0});
  h.excluded = {0, 1, 0};
  const search::AuctionOutcome none_left = search::run_auction(r, pinned, h, validator, graph::SearchAlgorithm::astar);
  EXPECT_FALSE(none_left.staffed);
  EXPECT_EQ(none_left.unstaffed, 1);
}

TEST(Auction, AReceiverWaitsUntilTheHandoffPlaceIsFree) {
  search::Fleet f = fleet_of({0, 5, 9}, {0.0, 0.0, 0.0});
  std::vector<std::tuple<VertexId, int, double>> asked;
  // Another robot holds the hand-off place until 70 s.
  f.free_to_stand = [&](VertexId v, int robot, double from, double stay) {
    asked.emplace_back(v, robot, from);
    EXPECT_EQ(stay, 5.0);
    return v == 5 ? std::max(from, 70.0) : from;
  };
  const Auctioned a = auction(f);
  ASSERT_TRUE(a.outcome.staffed);
  EXPECT_DOUBLE_EQ(a.outcome.finish, 70.0 + 5.0 + 40.0);
  ASSERT_FALSE(asked.empty());
  EXPECT_EQ(std::get<0>(asked.front()), 5u);
  EXPECT_DOUBLE_EQ(std::get<2>(asked.front()), 40.0);  // from when the payload is there
  // The pickup is no hand-off: a lone subtask never asks.
  asked.clear();
  graph::Roadmap r = two_lines();
  const std::vector<geometry::FreeSpace> none;
  graph::EdgeValidator validator(none, 0.1);
  std::vector<search::Subtask> alone{{.type = 0, .vertices = {0, 1, 2}, .duration = 20.0}};
  EXPECT_DOUBLE_EQ(search::run_auction(r, alone, f, validator, graph::SearchAlgorithm::astar).finish, 20.0);
  EXPECT_TRUE(asked.empty());
}

TEST(Auction, NoPickupBeforeTheRelease) {
  graph::Roadmap r = two_lines();
  const std::vector<geometry::FreeSpace> none;
  graph::EdgeValidator validator(none, 0.1);
  // The truck is at the pickup at once; released at 30 s, the payload leaves then.
  std::vector<search::Subtask> subtasks = flow();
  search::Fleet at_once = fleet_of({0, 5, 9}, {0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(search::run_auction(r, subtasks, at_once, validator, graph::SearchAlgorithm::astar, {}, 30.0).finish,
                   30.0 + 40.0 + 5.0 + 40.0);
  // A truck free only at 50 s counts from then.
  subtasks = flow();
  search::Fleet busy = fleet_of({0, 5, 9}, {50.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(search::run_auction(r, subtasks, busy, validator, graph::SearchAlgorithm::astar, {}, 30.0).finish,
                   50.0 + 85.0);
}

}  // namespace
}  // namespace itplan::test
