// A grounded STRIPS problem (Fikes and Nilsson 1971) and the Fast-Forward
// relaxed-plan heuristic (Hoffmann and Nebel 2001) that FFRob's task layer
// searches with (Garrett, Lozano-Perez and Kaelbling 2014).
// Paper: Section V (the FFRob baseline); the heuristic is FF's, not the paper's.
#pragma once

#include <limits>
#include <vector>

namespace itplan::baseline {

using Fact = int;
// The facts that hold, sorted ascending.
using State = std::vector<Fact>;

struct Action {
  std::vector<Fact> pre, add, del;
};

struct Problem {
  int num_facts = 0;
  std::vector<Action> actions;
  std::vector<Fact> goal;
};

bool holds(const State& state, Fact fact);
bool applicable(const State& state, const Action& action);
State apply_action(const State& state, const Action& action);

struct RelaxedPlan {
  static constexpr int kUnreachable = std::numeric_limits<int>::max();
  int h = kUnreachable;  // actions in the relaxed plan; 0 exactly in goal states
  // FF's helpful actions: those applicable in the state that add a fact the
  // relaxed plan needs at its first step, ascending.
  std::vector<int> helpful;
  bool reachable() const { return h != kUnreachable; }
};

class RelaxedPlanHeuristic {
 public:
  // Keeps a reference to `problem`.
  explicit RelaxedPlanHeuristic(const Problem& problem);

  // Builds the relaxed planning graph (delete effects ignored) layer by layer
  // from `state` until the goal holds, then extracts a relaxed plan backwards
  // through each fact's first achiever.
  RelaxedPlan evaluate(const State& state) const;

  // The actions applicable in `state`, ascending; disabled ones left out.
  std::vector<int> applicable_actions(const State& state) const;

  // Takes an action out for good, for example a move that a motion query
  // found impossible: the relaxed plans learn what the search learnt.
  void disable(int action) { disabled_.at(action) = 1; }
  bool disabled(int action) const { return disabled_[action] != 0; }

  const Problem& problem() const { return problem_; }

 private:
  const Problem& problem_;
  std::vector<std::vector<int>> needed_by_;  // per fact: actions with it as a precondition
  std::vector<std::vector<int>> added_by_;   // per fact: actions that add it
  std::vector<int> unconditional_;           // actions without preconditions
  std::vector<char> disabled_;
};

}  // namespace itplan::baseline
