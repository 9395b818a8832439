// FFRob's task-level search (Garrett, Lozano-Perez and Kaelbling 2014), which
// is FF's (Hoffmann and Nebel 2001): enforced hill climbing, breadth first
// over helpful actions from the current state until a state with a smaller
// relaxed-plan heuristic appears; when it meets a dead end, greedy best-first
// search over all actions from the start. Each action is also checked by the
// caller (FFRob's geometric conditions: here, motion queries) before its
// successor is generated; an action found impossible for good is taken out of
// the relaxed plans too, and hill climbing starts again from where it stands
// whenever that changed the heuristic.
// Paper: Section V (the FFRob baseline).
#pragma once

#include <itplan/baseline/Strips.hpp>
#include <itplan/core/StopCondition.hpp>

#include <functional>
#include <vector>

namespace itplan::baseline {

// Whether an action, applicable to a state symbolically, is feasible
// geometrically there: yes, not in this state (another robot in the way), or
// in no state (no motion joins its configurations).
enum class Feasibility { feasible, blocked, impossible };
using ActionCheck = std::function<Feasibility(const State& state, int action)>;

struct SearchLimits {
  long max_states = 200000;  // states evaluated, over both stages
  core::StopCondition stop;
};

struct SearchOutcome {
  bool found = false;
  bool unsolvable = false;            // proven: the relaxed problem has no plan, or every state was tried
  std::vector<int> plan;              // action indices from the start state
  bool hill_climbing_failed = false;  // the greedy best-first stage ran
  long expanded = 0;                  // states whose successors were generated
  long evaluated = 0;                 // heuristic evaluations
  long disabled = 0;                  // actions found impossible
  long restarts = 0;                  // hill climbing restarted on a changed heuristic
};

// Throws core::Stopped when `limits.stop` expires. Disables in
// `heuristic` the actions found impossible.
SearchOutcome ffrob_search(RelaxedPlanHeuristic& heuristic, const State& start, const ActionCheck& check,
                           const SearchLimits& limits = {});

}  // namespace itplan::baseline
