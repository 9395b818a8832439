#include <itplan/service/PlanChanges.hpp>

#include <itplan/planner/Status.hpp>
#include <itplan/schedule/PlanFacts.hpp>

#include <algorithm>
#include <set>

namespace itplan::service {

std::vector<Promise> promises_of(const planner::PlanResult& plan) {
  std::vector<Promise> out;
  for (std::size_t t = 0; t < plan.tasks.size(); ++t) {
    const int task = static_cast<int>(t);
    out.push_back({planner::to_string(plan.tasks[t].status),
                   schedule::event_time(plan.schedule, task, schedule::EventKind::pickup),
                   schedule::event_time(plan.schedule, task, schedule::EventKind::dropoff)});
  }
  return out;
}

std::vector<int> robots_changed(const planner::PlanResult& before, const planner::PlanResult& after) {
  std::vector<int> out;
  const auto& a = before.schedule.robots;
  const auto& b = after.schedule.robots;
  for (std::size_t r = 0; r < std::max(a.size(), b.size()); ++r) {
    bool same = r < a.size() && r < b.size() && a[r].points().size() == b[r].points().size();
    for (std::size_t i = 0; same && i < a[r].points().size(); ++i) {
      const auto& p = a[r].points()[i];
      const auto& q = b[r].points()[i];
      same = p.t == q.t && p.pose == q.pose;
    }
    if (!same) out.push_back(static_cast<int>(r));
  }
  return out;
}

void PlanChanges::record(long version, std::vector<Promise> promises, std::vector<int> robots) {
  Change change{version, {}, std::move(robots)};
  for (std::size_t t = 0; t < promises.size(); ++t) {
    const bool had = t < promises_.size();
    if (had && promises_[t] == promises[t]) continue;
    change.was.emplace_back(static_cast<int>(t), had ? std::optional<Promise>(promises_[t]) : std::nullopt);
  }
  promises_ = std::move(promises);
  version_ = version;
  if (change.was.empty() && change.robots.empty()) return;
  changes_.push_back(std::move(change));
  for (; changes_.size() > kept_; changes_.pop_front()) known_from_ = changes_.front().version;
}

PlanChanges::Since PlanChanges::since(long since) const {
  Since out;
  // The changes after `since` must all be kept.
  if (since < known_from_) {
    out.reload = true;
    return out;
  }
  std::set<int> seen, robots;
  for (const Change& c : changes_) {
    if (c.version <= since) continue;
    for (const auto& [task, was] : c.was)
      if (seen.insert(task).second) out.tasks.emplace_back(task, was);  // its promise at `since`
    robots.insert(c.robots.begin(), c.robots.end());
  }
  // Changed and changed back: nothing moved.
  std::erase_if(out.tasks, [&](const auto& entry) {
    return entry.second && static_cast<std::size_t>(entry.first) < promises_.size() &&
           *entry.second == promises_[entry.first];
  });
  std::sort(out.tasks.begin(), out.tasks.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  out.robots.assign(robots.begin(), robots.end());
  return out;
}

std::vector<std::pair<int, std::optional<Promise>>> PlanChanges::latest() const {
  if (changes_.empty() || changes_.back().version != version_) return {};
  return changes_.back().was;
}

}  // namespace itplan::service
