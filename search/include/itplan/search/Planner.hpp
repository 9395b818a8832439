// The library's front door: a planner's lifecycle over one scenario, built in
// C++ or loaded from a file. Build once (templates, tiling and roadmaps,
// Sections IV-A to IV-D of the report), then answer many queries (payloads
// to move: the single search of Section IV-E, the auction of IV-F and the
// schedule), each from the robots' starts; forget a query and keep the
// roadmap and every edge verdict learnt so far.
//
//   itplan::search::Planner planner(std::move(scenario), /*seed=*/7);
//   planner.build();
//   auto result = planner.plan({.tasks = {{"crate", {5, 30}, {95, 30}, 1.0}}});
//   if (result.status == itplan::search::Status::solved) ... result.schedule.makespan ...
#pragma once

#include <itplan/search/ItPlanner.hpp>
#include <itplan/search/ScenarioCheck.hpp>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

namespace itplan::search {

// A scenario that check_scenario rejects; every problem with its key path.
class InvalidScenario : public std::invalid_argument {
 public:
  explicit InvalidScenario(std::vector<Problem> problems);
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Problem> problems_;
};

struct PlanRequest {
  std::vector<Task> tasks;    // payloads to move; empty: the scenario's own tasks
  double time_limit_s = 0.0;  // wall-clock limit for this query; 0: none
  Method method = Method::it;  // or the FFRob baseline
};

class Planner {
 public:
  // Checks the scenario (throws InvalidScenario) and computes each agent
  // type's free space. Every placement needs a pose.
  Planner(Scenario scenario, std::uint64_t seed);

  // Builds the templates and the combined roadmap: solved, or timeout.
  // Throws templates::TemplateError for a template that cannot be built.
  Status build(double time_limit_s = 0.0);
  bool built() const { return built_; }

  // Plans and schedules the request's tasks, in order, from the robots'
  // starts. Throws std::logic_error before build(), std::invalid_argument
  // for a task outside the world or with a bad radius or a duplicate name.
  PlanResult plan(const PlanRequest& request = {});
  // Drops the last query's task nodes; the roadmap and its verdicts stay.
  void forget();

  const Scenario& scenario() const { return *scenario_; }
  const graph::Roadmap& roadmap() const { return planner_->roadmap(); }
  const std::vector<geometry::FreeSpace>& free_spaces() const { return spaces_; }

 private:
  std::unique_ptr<Scenario> scenario_;  // stable address: planner_ refers to it
  std::vector<geometry::FreeSpace> spaces_;
  std::unique_ptr<ItPlanner> planner_;
  std::vector<Task> own_tasks_;
  bool built_ = false;
};

}  // namespace itplan::search
