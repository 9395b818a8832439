#include <itplan/baseline/ForwardSearch.hpp>

#include <cstdint>
#include <deque>
#include <queue>
#include <tuple>
#include <unordered_map>

namespace itplan::baseline {
namespace {

struct StateHash {
  std::size_t operator()(const State& s) const {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the facts
    for (const Fact f : s) {
      h ^= static_cast<std::uint64_t>(f);
      h *= 1099511628211ull;
    }
    return static_cast<std::size_t>(h);
  }
};

struct Node {
  State state;
  int parent = -1;
  int action = -1;  // that led from the parent
  RelaxedPlan h;
};

class Search {
 public:
  Search(RelaxedPlanHeuristic& heuristic, const ActionCheck& check, const SearchLimits& limits, SearchOutcome& out)
      : heuristic_(heuristic), check_(check), limits_(limits), out_(out) {}

  RelaxedPlan evaluate(const State& s) {
    limits_.stop.check();
    ++out_.evaluated;
    return heuristic_.evaluate(s);
  }
  bool over_budget() const { return out_.evaluated >= limits_.max_states; }

  std::vector<int> successors(const State& s, const std::vector<int>* only) {
    ++out_.expanded;
    std::vector<int> out;
    const std::vector<int> candidates = only ? *only : heuristic_.applicable_actions(s);
    for (const int a : candidates) {
      if (heuristic_.disabled(a)) continue;  // a helpful list from before it was found impossible
      switch (check_(s, a)) {
        case Feasibility::feasible:
          out.push_back(a);
          break;
        case Feasibility::blocked:
          break;
        case Feasibility::impossible:
          heuristic_.disable(a);
          ++out_.disabled;
          break;
      }
    }
    return out;
  }

  std::vector<int> plan_to(const std::vector<Node>& nodes, int at) const {
    std::vector<int> plan;
    for (; nodes[at].parent >= 0; at = nodes[at].parent) plan.push_back(nodes[at].action);
    return {plan.rbegin(), plan.rend()};
  }

  // Enforced hill climbing with helpful actions; false at a dead end.
  bool hill_climb(const State& start, const RelaxedPlan& h0) {
    State current = start;
    RelaxedPlan h = h0;
    while (h.h > 0) {
      const long disabled_before = out_.disabled;
      std::vector<Node> nodes{{current, -1, -1, h}};
      std::unordered_map<State, int, StateHash> seen{{current, 0}};
      bool improved = false;
      for (std::size_t i = 0; i < nodes.size() && !improved; ++i) {
        const std::vector<int> helpful = nodes[i].h.helpful;
        for (const int a : successors(nodes[i].state, &helpful)) {
          State next = apply_action(nodes[i].state, heuristic_.problem().actions[a]);
          if (seen.count(next)) continue;
          if (over_budget()) return false;
          RelaxedPlan hn = evaluate(next);
          seen.emplace(next, static_cast<int>(nodes.size()));
          nodes.push_back({std::move(next), static_cast<int>(i), a, std::move(hn)});
          const Node& added = nodes.back();
          if (!added.h.reachable()) continue;
          if (added.h.h < h.h) {
            for (const int step : plan_to(nodes, static_cast<int>(nodes.size()) - 1)) out_.plan.push_back(step);
            current = added.state;
            h = added.h;
            improved = true;
            break;
          }
        }
      }
      if (improved) continue;
      // What the breadth-first search learnt may have changed every estimate: look again from here.
      if (out_.disabled == disabled_before || over_budget()) return false;
      ++out_.restarts;
      h = evaluate(current);
      if (!h.reachable()) return false;
    }
    return true;
  }

  // Greedy best-first search on the heuristic, ties to the state generated first.
  // Its own loop, not graph's: states are symbolic (sets of facts, hashed),
  // ordered by FF's estimate alone, and made as they are reached.
  bool best_first(const State& start, const RelaxedPlan& h0) {
    std::vector<Node> nodes{{start, -1, -1, h0}};
    std::unordered_map<State, int, StateHash> seen{{start, 0}};
    using Entry = std::tuple<int, int>;  // (h, node)
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    open.emplace(h0.h, 0);
    while (!open.empty()) {
      const int i = std::get<1>(open.top());
      open.pop();
      if (nodes[i].h.h == 0) {
        out_.plan = plan_to(nodes, i);
        return true;
      }
      for (const int a : successors(nodes[i].state, nullptr)) {
        State next = apply_action(nodes[i].state, heuristic_.problem().actions[a]);
        if (seen.count(next)) continue;
        if (over_budget()) return false;
        RelaxedPlan hn = evaluate(next);
        const int id = static_cast<int>(nodes.size());
        seen.emplace(next, id);
        const bool alive = hn.reachable();
        nodes.push_back({std::move(next), i, a, std::move(hn)});
        if (alive) open.emplace(nodes.back().h.h, id);
      }
    }
    out_.unsolvable = true;
    return false;
  }

 private:
  RelaxedPlanHeuristic& heuristic_;
  const ActionCheck& check_;
  const SearchLimits& limits_;
  SearchOutcome& out_;
};

}  // namespace

SearchOutcome ffrob_search(RelaxedPlanHeuristic& heuristic, const State& start, const ActionCheck& check,
                           const SearchLimits& limits) {
  SearchOutcome out;
  Search search(heuristic, check, limits, out);
  const RelaxedPlan h0 = search.evaluate(start);
  if (!h0.reachable()) {
    out.unsolvable = true;  // not even without delete effects
    return out;
  }
  if (search.hill_climb(start, h0)) {
    out.found = true;
    return out;
  }
  out.plan.clear();
  out.hill_climbing_failed = true;
  out.found = search.best_first(start, h0);
  return out;
}

}  // namespace itplan::baseline
