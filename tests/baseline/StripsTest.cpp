// The FF heuristic and FFRob's search on small hand-made problems whose
// answers can be worked out by hand.
#include <itplan/baseline/ForwardSearch.hpp>
#include <itplan/baseline/Strips.hpp>

#include <gtest/gtest.h>

namespace itplan::baseline {
namespace {

// A line of places 0..n-1, moving one step right at a time; goal: the last place.
Problem line(int n) {
  Problem p;
  p.num_facts = n;
  for (int i = 0; i + 1 < n; ++i) p.actions.push_back({{i}, {i + 1}, {i}});
  p.goal = {n - 1};
  return p;
}

const ActionCheck kAnything = [](const State&, int) { return Feasibility::feasible; };

TEST(RelaxedPlan, CountsTheStepsOfAChainAndNamesTheFirstAsHelpful) {
  const Problem p = line(5);
  const RelaxedPlanHeuristic h(p);
  const RelaxedPlan at0 = h.evaluate({0});
  EXPECT_EQ(at0.h, 4);
  EXPECT_EQ(at0.helpful, std::vector<int>{0});
  EXPECT_EQ(h.evaluate({2}).h, 2);
  EXPECT_EQ(h.evaluate({4}).h, 0);
  EXPECT_TRUE(h.evaluate({4}).helpful.empty());
}

TEST(RelaxedPlan, IgnoresDeletesAndSharesAnActionBetweenGoals) {
  // One action gives both goals; another gives one of them for free from a fact it deletes.
  Problem p;
  p.num_facts = 4;  // 0 start, 1 g1, 2 g2, 3 spare
  p.actions = {{{0}, {1, 2}, {0}}, {{3}, {1}, {3}}};
  p.goal = {1, 2};
  const RelaxedPlanHeuristic h(p);
  EXPECT_EQ(h.evaluate({0}).h, 1);
  EXPECT_EQ(h.evaluate({0, 3}).h, 1);         // action 0 covers both goals; action 1 is not needed
  EXPECT_FALSE(h.evaluate({3}).reachable());  // g2 has no achiever without fact 0
}

TEST(RelaxedPlan, ApplicableActionsAreFoundOnceEach) {
  Problem p;
  p.num_facts = 3;
  p.actions = {{{0, 1}, {2}, {}}, {{1}, {2}, {}}, {{2}, {0}, {}}};
  p.goal = {2};
  const RelaxedPlanHeuristic h(p);
  EXPECT_EQ(h.applicable_actions({0, 1}), (std::vector<int>{0, 1}));
  EXPECT_EQ(apply_action({0, 1}, p.actions[0]), (State{0, 1, 2}));
  EXPECT_THROW(RelaxedPlanHeuristic(Problem{1, {{{0}, {5}, {}}}, {0}}), UsageError);
}

TEST(FfrobSearch, HillClimbsAlongAChain) {
  const Problem p = line(6);
  RelaxedPlanHeuristic h(p);
  const SearchOutcome out = ffrob_search(h, {0}, kAnything);
  ASSERT_TRUE(out.found);
  EXPECT_EQ(out.plan, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_FALSE(out.hill_climbing_failed);
  EXPECT_EQ(out.evaluated, 6);  // the start and one state per step
}

// Facts 0 p, 1 q, 2 r. X: p -> q, Y: q -> p (each deleting the other), so
// the goal {p, q} never holds through them although the relaxation says one
// step; Z: p -> r and W: r -> {p, q} reach it. Only X is helpful at the start.
Problem trap() {
  Problem p;
  p.num_facts = 3;
  p.actions = {{{0}, {1}, {0}}, {{1}, {0}, {1}}, {{0}, {2}, {0}}, {{2}, {0, 1}, {2}}};
  p.goal = {0, 1};
  return p;
}

TEST(FfrobSearch, FallsBackToBestFirstWhenHillClimbingMeetsADeadEnd) {
  const Problem p = trap();
  RelaxedPlanHeuristic h(p);
  EXPECT_EQ(h.evaluate({0}).helpful, std::vector<int>{0});
  const SearchOutcome out = ffrob_search(h, {0}, kAnything);
  ASSERT_TRUE(out.found);
  EXPECT_TRUE(out.hill_climbing_failed);
  EXPECT_EQ(out.plan, (std::vector<int>{2, 3}));
}

TEST(FfrobSearch, ProvesUnsolvableAfterTryingEveryState) {
  Problem p = trap();
  p.actions.pop_back();  // no W
  RelaxedPlanHeuristic h(p);
  const SearchOutcome out = ffrob_search(h, {0}, kAnything);
  EXPECT_FALSE(out.found);
  EXPECT_TRUE(out.unsolvable);
  EXPECT_FALSE(ffrob_search(h, {2}, kAnything).found);  // r: no achiever of the goal at all
}

TEST(FfrobSearch, RespectsTheGeometricCheckAndTheStateBudget) {
  const Problem p = trap();
  RelaxedPlanHeuristic h(p);
  // W blocked geometrically: no plan, and every state was tried.
  const SearchOutcome blocked =
      ffrob_search(h, {0}, [](const State&, int a) { return a == 3 ? Feasibility::blocked : Feasibility::feasible; });
  EXPECT_FALSE(blocked.found);
  EXPECT_TRUE(blocked.unsolvable);
  EXPECT_FALSE(h.disabled(3));
  const SearchOutcome tight = ffrob_search(h, {0}, kAnything, {.max_states = 2, .stop = {}});
  EXPECT_FALSE(tight.found);
  EXPECT_FALSE(tight.unsolvable);  // gave up, proved nothing
  EXPECT_LE(tight.evaluated, 2);
}

// A chain 0 -> 1 -> 2 -> 3 with a detour 0 -> 4 -> 5 -> 6 -> 3 that the
// relaxation ranks worse; the step 1 -> 2 turns out impossible.
TEST(FfrobSearch, LearnsOfAnImpossibleActionAndClimbsAgainFromWhereItStands) {
  Problem p;
  p.num_facts = 7;
  p.actions = {{{0}, {1}, {0}}, {{1}, {2}, {1}}, {{2}, {3}, {2}}, {{1}, {0}, {1}},
               {{0}, {4}, {0}}, {{4}, {5}, {4}}, {{5}, {6}, {5}}, {{6}, {3}, {6}}};
  p.goal = {3};
  RelaxedPlanHeuristic h(p);
  const SearchOutcome out = ffrob_search(
      h, {0}, [](const State&, int a) { return a == 1 ? Feasibility::impossible : Feasibility::feasible; });
  ASSERT_TRUE(out.found);
  EXPECT_TRUE(h.disabled(1));
  EXPECT_EQ(out.disabled, 1);
  EXPECT_GE(out.restarts, 1);
  EXPECT_FALSE(out.hill_climbing_failed);
  EXPECT_EQ(out.plan, (std::vector<int>{0, 3, 4, 5, 6, 7}));  // there and back, then the detour
  EXPECT_EQ(h.evaluate({1}).helpful, std::vector<int>{3});    // back, now that the chain is cut
}

TEST(FfrobSearch, StopsWhenTheTimeLimitHasRunOut) {
  const Problem p = line(4);
  RelaxedPlanHeuristic h(p);
  EXPECT_THROW(ffrob_search(h, {0}, kAnything, {.stop = core::StopCondition::after(0)}), core::Stopped);
}

}  // namespace
}  // namespace itplan::baseline
