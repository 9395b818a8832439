#include <itplan/search/Planner.hpp>

#include <cmath>
#include <set>

namespace itplan::search {
namespace {

std::string joined(const std::vector<Problem>& problems) {
  std::string out = "invalid scenario:";
  for (const auto& p : problems)
    if (p.severity == Severity::error) out += "\n  " + p.path + ": " + p.message;
  return out;
}

void check_tasks(const Scenario& s, const std::vector<Task>& tasks) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const Task& t = tasks[i];
    const std::string where = "tasks[" + std::to_string(i) + "] ('" + t.name + "'): ";
    if (t.name.empty() || !names.insert(t.name).second)
      throw std::invalid_argument(where + "every task needs a name of its own");
    for (const auto& p : {t.start, t.goal})
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !s.world.bounds.contains(p))
        throw std::invalid_argument(where + "start and goal must lie within the world's bounds");
    if (!(t.radius > 0.0) || !std::isfinite(t.radius)) throw std::invalid_argument(where + "expected a radius above 0");
  }
}

}  // namespace

InvalidScenario::InvalidScenario(std::vector<Problem> problems)
    : std::invalid_argument(joined(problems)), problems_(std::move(problems)) {}

Planner::Planner(Scenario scenario, std::uint64_t seed) : scenario_(std::make_unique<Scenario>(std::move(scenario))) {
  ScenarioCheck check = check_scenario(*scenario_);
  if (!check.ok()) throw InvalidScenario(std::move(check.problems));
  spaces_ = std::move(check.free_spaces);
  own_tasks_ = scenario_->tasks;
  planner_ = std::make_unique<ItPlanner>(*scenario_, spaces_, seed);
}

Status Planner::build(double time_limit_s) {
  const auto stop = time_limit_s > 0 ? geometry::StopCondition::after(time_limit_s) : geometry::StopCondition();
  const Status status = planner_->setup(stop);
  built_ = status == Status::solved;
  return status;
}

PlanResult Planner::plan(const PlanRequest& request) {
  if (!built_) throw std::logic_error("Planner::plan: build() first");
  const std::vector<Task>& tasks = request.tasks.empty() ? own_tasks_ : request.tasks;
  check_tasks(*scenario_, tasks);
  scenario_->tasks = tasks;  // the planner reads the tasks from its scenario
  const auto stop =
      request.time_limit_s > 0 ? geometry::StopCondition::after(request.time_limit_s) : geometry::StopCondition();
  return planner_->solve(stop, request.method);
}

void Planner::forget() { planner_->forget(); }

}  // namespace itplan::search
