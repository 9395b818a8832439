#include <itplan/planner/Planner.hpp>

#include <itplan/Error.hpp>
#include <itplan/planner/QueryContext.hpp>
#include <itplan/planner/ScenarioTemplates.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>
#include <itplan/search/TaskFlow.hpp>

#include <chrono>

namespace itplan::planner {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::vector<geometry::FreeSpace> checked_free_spaces(const scenario::Scenario& s) {
  scenario::ScenarioCheck check = scenario::check_scenario(s);
  if (!check.ok()) throw scenario::InvalidScenario(std::move(check.problems));
  return std::move(check.free_spaces);
}

void require_plannable(const scenario::Scenario& s, const std::vector<geometry::FreeSpace>& spaces) {
  if (spaces.size() != s.agent_types.size()) throw UsageError("Planner: one free space per agent type is needed");
  for (std::size_t t = 0; t < spaces.size(); ++t)
    if (spaces[t].agent_type().name != s.agent_types[t].name)
      throw UsageError("Planner: free space " + std::to_string(t) + " is not agent type '" + s.agent_types[t].name +
                       "''s");
  for (std::size_t i = 0; i < s.placements.size(); ++i) {
    if (!s.placements[i].pose)
      throw UsageError("Planner: placements[" + std::to_string(i) +
                       "] has no pose; resolve automatic placements first (placement::place_templates)");
    if (!s.find_template(s.placements[i].template_name))
      throw UsageError("Planner: placements[" + std::to_string(i) + "] names an unknown template");
  }
  for (const auto& r : s.robots)
    if (!s.find_agent_type(r.type))
      throw UsageError("Planner: robot '" + r.name + "' has an unknown agent type; check_scenario first");
}

// Candidates the improvement loop may make for a query. One payload has
// nobody to share robots with; the baseline is the paper's, as it plans.
long improvement_budget(const scenario::Scenario& s, Method method, std::size_t tasks) {
  return method == Method::it && tasks >= 2 ? s.planner.improvement_iterations : 0;
}

}  // namespace

Planner::Planner(scenario::Scenario scenario, std::uint64_t seed) : built_(std::make_unique<BuiltRoadmap>()) {
  built_->spaces = checked_free_spaces(scenario);
  require_plannable(scenario, built_->spaces);
  built_->scenario = std::move(scenario);
  built_->seed = seed;
}

Planner::Planner(scenario::Scenario scenario, std::vector<geometry::FreeSpace> free_spaces, std::uint64_t seed)
    : built_(std::make_unique<BuiltRoadmap>()) {
  require_plannable(scenario, free_spaces);
  built_->scenario = std::move(scenario);
  built_->spaces = std::move(free_spaces);
  built_->seed = seed;
}

const BuiltRoadmap& Planner::state() const {
  if (!built_) throw UsageError("Planner: used after it was moved from");
  return *built_;
}

Status Planner::build(const core::StopCondition& stop) {
  if (!built_) throw UsageError("Planner: used after it was moved from");
  if (built_->built) return Status::solved;
  try {
    build_all(stop);
  } catch (const core::Stopped& e) {
    return status_of(e.reason);
  }
  built_->as_built = built_->combined.roadmap.mark();
  built_->built = true;
  return Status::solved;
}

void Planner::build_all(const core::StopCondition& stop) {
  BuiltRoadmap& b = *built_;
  auto t0 = Clock::now();
  b.templates.clear();
  for (std::size_t t = 0; t < b.scenario.templates.size(); ++t) {
    stop.check();
    for (auto& variant : build_scenario_template_variants(b.scenario, t, b.seed, stop))
      b.templates.push_back(std::move(variant));
  }
  b.build_stats.templates_s = since(t0);

  t0 = Clock::now();
  templates::CombinedRoadmapInput in;
  in.types = &b.scenario.agent_types;
  in.spaces = &b.spaces;
  in.templates = &b.templates;
  for (const auto& p : b.scenario.placements)
    in.placements.push_back({b.scenario.template_index(p.template_name), *p.pose});
  for (const auto& r : b.scenario.robots) in.anchors.push_back({b.scenario.agent_type_index(r.type), r.start});
  in.prm = b.scenario.planner.prm;
  in.seed = b.seed;
  in.stop = stop;
  b.combined = templates::build_combined_roadmap(in);
  b.build_stats.roadmaps_s = since(t0);
  b.payload_speed = search::payload_speed_bound(b.combined.roadmap, b.scenario.agent_types);
}

void Planner::forget() {
  if (!built()) return;
  if (built_->leased) throw UsageError("Planner::forget: a Session is open on this planner; close it first");
  built_->forget();
}

RoadmapLease Planner::lease(RoadmapLease::OnReturn on_return) {
  if (!built()) throw UsageError("Planner: build() first");
  return RoadmapLease(*built_, on_return);
}

PlanResult Planner::plan(const PlanRequest& request) {
  if (!built()) throw UsageError("Planner::plan: build() first");
  const scenario::Scenario& s = built_->scenario;
  const std::vector<scenario::Task>& tasks = request.tasks.empty() ? s.tasks : request.tasks;
  if (!request.tasks.empty()) {
    std::vector<scenario::Problem> problems = scenario::check_tasks(s, tasks);
    std::erase_if(problems, [](const scenario::Problem& p) { return p.severity != scenario::Severity::error; });
    if (!problems.empty()) throw scenario::InvalidScenario(std::move(problems));
  }
  const core::StopCondition stop = request.stop.within(request.time_limit_s);
  // The query's task nodes stay in the roadmap after it (roadmap()), until forget().
  QueryContext context(lease(RoadmapLease::OnReturn::keep_task_nodes), request.method);
  context.resize_tasks(tasks.size());

  PlanResult result;
  result.queried = tasks;
  result.stats = built_->build_stats;
  CoordinatedRun run{.tasks = &tasks,
                     .improvement_iterations = improvement_budget(s, request.method, tasks.size()),
                     .progress = request.progress};
  for (std::size_t i = 0; i < tasks.size(); ++i) run.ids.push_back(static_cast<int>(i));
  CoordinatedOutcome outcome = context.coordinate(std::move(run), result.stats, stop);
  result.tasks = std::move(outcome.plans);
  result.status = overall_status(result.tasks);
  context.write_figures(result, outcome.reorders);
  result.stats.improvement = outcome.improvement;
  result.stats.makespan_bound = context.bound_for(result);
  return result;
}

}  // namespace itplan::planner
