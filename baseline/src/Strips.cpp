#include <itplan/Error.hpp>
#include <itplan/baseline/Strips.hpp>

#include <algorithm>
#include <deque>
#include <stdexcept>

namespace itplan::baseline {
namespace {
constexpr int kInf = std::numeric_limits<int>::max();
}

bool holds(const State& state, Fact fact) { return std::binary_search(state.begin(), state.end(), fact); }

bool applicable(const State& state, const Action& action) {
  return std::all_of(action.pre.begin(), action.pre.end(), [&](Fact f) { return holds(state, f); });
}

State apply_action(const State& state, const Action& action) {
  State next;
  next.reserve(state.size() + action.add.size());
  for (const Fact f : state)
    if (std::find(action.del.begin(), action.del.end(), f) == action.del.end()) next.push_back(f);
  next.insert(next.end(), action.add.begin(), action.add.end());
  std::sort(next.begin(), next.end());
  next.erase(std::unique(next.begin(), next.end()), next.end());
  return next;
}

RelaxedPlanHeuristic::RelaxedPlanHeuristic(const Problem& problem)
    : problem_(problem),
      needed_by_(problem.num_facts),
      added_by_(problem.num_facts),
      disabled_(problem.actions.size(), 0) {
  auto check = [&](Fact f) {
    if (f < 0 || f >= problem.num_facts) throw UsageError("baseline::Problem: a fact out of range");
  };
  for (std::size_t a = 0; a < problem.actions.size(); ++a) {
    const Action& action = problem.actions[a];
    for (const Fact f : action.pre) check(f), needed_by_[f].push_back(static_cast<int>(a));
    for (const Fact f : action.add) check(f), added_by_[f].push_back(static_cast<int>(a));
    for (const Fact f : action.del) check(f);
    if (action.pre.empty()) unconditional_.push_back(static_cast<int>(a));
  }
  for (const Fact f : problem.goal) check(f);
}

std::vector<int> RelaxedPlanHeuristic::applicable_actions(const State& state) const {
  std::vector<int> out;
  for (const int a : unconditional_)
    if (!disabled_[a]) out.push_back(a);
  for (const Fact f : state) {
    for (const int a : needed_by_[f]) {
      // Each action once: found through its first precondition.
      const Action& action = problem_.actions[a];
      if (!disabled_[a] && action.pre.front() == f && applicable(state, action)) out.push_back(a);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

RelaxedPlan RelaxedPlanHeuristic::evaluate(const State& state) const {
  const auto& actions = problem_.actions;
  std::vector<int> level(problem_.num_facts, kInf);
  std::vector<int> achiever(problem_.num_facts, -1);
  std::vector<int> unmet(actions.size());
  for (std::size_t a = 0; a < actions.size(); ++a) unmet[a] = static_cast<int>(actions[a].pre.size());

  // Breadth first over facts: unit costs make this the layered planning graph.
  std::deque<Fact> queue;
  for (const Fact f : state) {
    level[f] = 0;
    queue.push_back(f);
  }
  auto fire = [&](int a, int at) {
    if (disabled_[a]) return;
    for (const Fact g : actions[a].add) {
      if (level[g] != kInf) continue;
      level[g] = at + 1;
      achiever[g] = a;
      queue.push_back(g);
    }
  };
  for (const int a : unconditional_) fire(a, 0);
  auto goal_reached = [&] {
    return std::all_of(problem_.goal.begin(), problem_.goal.end(), [&](Fact g) { return level[g] != kInf; });
  };
  while (!queue.empty() && !goal_reached()) {
    const Fact f = queue.front();
    queue.pop_front();
    for (const int a : needed_by_[f])
      if (--unmet[a] == 0) fire(a, level[f]);  // f is its last precondition to appear, so the deepest
  }

  RelaxedPlan result;
  if (!goal_reached()) return result;
  int depth = 0;
  for (const Fact g : problem_.goal) depth = std::max(depth, level[g]);
  std::vector<std::vector<Fact>> needed(depth + 1);
  std::vector<char> listed(problem_.num_facts, 0);
  auto need = [&](Fact f) {
    if (level[f] == 0 || listed[f]) return;
    listed[f] = 1;
    needed[level[f]].push_back(f);
  };
  for (const Fact g : problem_.goal) need(g);
  std::vector<char> chosen(actions.size(), 0);
  std::vector<int> achieved_at(problem_.num_facts, -1);  // the layer a chosen action makes the fact true for
  result.h = 0;
  for (int i = depth; i >= 1; --i) {
    // `needed[i]` may grow while we walk it only through facts of lower layers, so indices stay valid.
    for (std::size_t k = 0; k < needed[i].size(); ++k) {
      const Fact g = needed[i][k];
      if (achieved_at[g] == i) continue;
      const int a = achiever[g];
      if (!chosen[a]) {
        chosen[a] = 1;
        ++result.h;
      }
      for (const Fact p : actions[a].pre) need(p);
      for (const Fact q : actions[a].add) achieved_at[q] = i;
    }
  }
  if (depth >= 1) {
    for (const Fact g : needed[1])
      for (const int a : added_by_[g])
        if (!disabled_[a] && applicable(state, actions[a])) result.helpful.push_back(a);
    std::sort(result.helpful.begin(), result.helpful.end());
    result.helpful.erase(std::unique(result.helpful.begin(), result.helpful.end()), result.helpful.end());
  }
  return result;
}

}  // namespace itplan::baseline
