// The order the coordinator tries its tasks in, and the priorities it gave
// on the way (task a put before task b stays before it): the state every
// coordination policy reads and moves (planner/Coordinator.hpp).
#pragma once

#include <algorithm>
#include <set>
#include <utility>
#include <vector>

namespace itplan::planner {

class TaskOrder {
 public:
  explicit TaskOrder(int tasks) {
    for (int i = 0; i < tasks; ++i) order_.push_back(i);
  }

  int size() const { return static_cast<int>(order_.size()); }
  int operator[](int position) const { return order_[position]; }
  const std::vector<int>& tasks() const { return order_; }
  // How often a task was given priority over an earlier one.
  long reorders() const { return reorders_; }
  // Whether task `a` was given priority over task `b`.
  bool gave_priority(int a, int b) const { return before_.count({a, b}) > 0; }
  // Whether task `t` may be tried at `position`: no task it must follow comes there or later.
  bool may_go_at(int t, int position) const {
    for (const auto& [a, b] : before_) {
      if (b != t || a == t) continue;
      if (std::find(order_.begin() + position, order_.end(), a) != order_.end()) return false;
    }
    return true;
  }
  // The task at `from` tried at `to` (<= from) instead; those between move one on.
  void move(int from, int to) { std::rotate(order_.begin() + to, order_.begin() + from, order_.begin() + from + 1); }
  // The same, and it keeps priority over the task it passed at `to`.
  void give_priority(int from, int to) {
    before_.insert({order_[from], order_[to]});
    move(from, to);
    ++reorders_;
  }

 private:
  std::vector<int> order_;
  std::set<std::pair<int, int>> before_;  // (a, b): task a keeps priority over task b
  long reorders_ = 0;
};

}  // namespace itplan::planner
