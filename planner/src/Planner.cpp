#include <itplan/planner/Coordinator.hpp>
#include <itplan/planner/Planner.hpp>

#include <itplan/Error.hpp>
#include <itplan/baseline/FfrobPlanner.hpp>
#include <itplan/core/Rng.hpp>
#include <itplan/geometry/Motion.hpp>
#include <itplan/planner/ScenarioTemplates.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>
#include <itplan/schedule/Schedule.hpp>
#include <itplan/search/PathSmoothing.hpp>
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

}  // namespace

long Planner::improvement_budget(Method method, std::size_t tasks) const {
  // One payload has nobody to share robots with; the baseline is the paper's, as it plans.
  return method == Method::it && tasks >= 2 ? scenario_.planner.improvement_iterations : 0;
}

schedule::MakespanBound Planner::bound_for(const PlanResult& result) const {
  schedule::BoundFleet fleet;
  for (const auto& robot : scenario_.robots) {
    fleet.type.push_back(scenario_.agent_type_index(robot.type));
    fleet.start.push_back(robot.start);
  }
  // Over the tasks the makespan covers: those scheduled.
  std::vector<scenario::Task> scheduled;
  for (const TaskPlan& plan : result.tasks)
    if (plan.status == Status::solved) scheduled.push_back(result.queried[plan.task]);
  return schedule::makespan_lower_bound(combined_.roadmap, scenario_.agent_types, spaces_, fleet, scheduled);
}

Planner::Planner(scenario::Scenario scenario, std::uint64_t seed) : scenario_(std::move(scenario)), seed_(seed) {
  spaces_ = checked_free_spaces(scenario_);
  require_plannable(scenario_, spaces_);
}

Planner::Planner(scenario::Scenario scenario, std::vector<geometry::FreeSpace> free_spaces, std::uint64_t seed)
    : scenario_(std::move(scenario)), spaces_(std::move(free_spaces)), seed_(seed) {
  require_plannable(scenario_, spaces_);
}

Status Planner::build(const core::StopCondition& stop) {
  if (built_.on) return Status::solved;
  try {
    build_all(stop);
  } catch (const core::Stopped& e) {
    return status_of(e.reason);
  }
  as_built_ = combined_.roadmap.mark();
  built_.on = true;
  return Status::solved;
}

void Planner::build_all(const core::StopCondition& stop) {
  auto t0 = Clock::now();
  templates_.clear();
  for (std::size_t t = 0; t < scenario_.templates.size(); ++t) {
    stop.check();
    for (auto& variant : build_scenario_template_variants(scenario_, t, seed_, stop))
      templates_.push_back(std::move(variant));
  }
  build_stats_.templates_s = since(t0);

  t0 = Clock::now();
  templates::CombinedRoadmapInput in;
  in.types = &scenario_.agent_types;
  in.spaces = &spaces_;
  in.templates = &templates_;
  for (const auto& p : scenario_.placements)
    in.placements.push_back({scenario_.template_index(p.template_name), *p.pose});
  for (const auto& r : scenario_.robots) in.anchors.push_back({scenario_.agent_type_index(r.type), r.start});
  in.prm = scenario_.planner.prm;
  in.seed = seed_;
  in.stop = stop;
  combined_ = templates::build_combined_roadmap(in);
  build_stats_.roadmaps_s = since(t0);
  payload_speed_ = search::payload_speed_bound(combined_.roadmap, scenario_.agent_types);
}

void Planner::forget() {
  if (!built_.on) return;
  combined_.roadmap.rewind(as_built_);
  task_nodes_.clear();
  lattice_joins_.clear();
}

const search::TaskNodes& Planner::add_nodes_for(const scenario::Task& task, int index) {
  // The same poses for both methods: the rng depends on the seed and the task only.
  core::Rng rng(core::derive_seed(seed_, core::SeedStream::task_poses, static_cast<std::uint64_t>(index)));
  // A task's nodes are added when it is first planned: they join its poses
  // to the layers, which later searches may use, so the order counts.
  search::TaskNodes& nodes = task_nodes_[static_cast<std::size_t>(index)];
  if (nodes.start != graph::kNone) return nodes;
  nodes = (search::add_task_nodes(combined_.roadmap, index, task, scenario_.agent_types, spaces_, combined_.layers,
                                  static_cast<std::size_t>(scenario_.planner.prm.k), rng));
  return nodes;
}

search::TaskFlow Planner::task_flow(const scenario::Task& task, const search::TaskNodes& nodes, Method method,
                                    search::Fleet& fleet, graph::EdgeValidator& validator, PlanStats& stats,
                                    const core::StopCondition& stop) {
  if (method == Method::it) {
    // Only where a robot can go: a layer component without a robot of its
    // type carries no subtask.
    staffed_.forbid_unstaffed(combined_.roadmap, combined_.anchor_vertices);
    const search::TaskFlowQuery query{
        .task = &task,
        .nodes = &nodes,
        .types = &scenario_.agent_types,
        .algorithm = scenario_.planner.search,
        .payload_speed = payload_speed_,
        .spaces = &spaces_,
        .resolution = scenario_.planner.prm.resolution,
        .smoothing_seed = core::derive_seed(seed_, core::SeedStream::path_smoothing,
                                            static_cast<std::uint64_t>(combined_.roadmap.vertex(nodes.start).task)),
        .smoothing = scenario_.planner.smoothing,
        .samples = scenario_.planner.prm.samples,
        .lattice = &lattice_joins_,
        .templates = &scenario_.templates};
    const auto search = [&] {
      search::TaskFlowStats flow_stats;
      search::TaskFlow flow = search::plan_task_flow(combined_.roadmap, query, fleet, validator, flow_stats, stop);
      stats.motion_queries += flow_stats.roadmap_searches;
      stats.graph_searches += flow_stats.graph_searches;
      stats.auction_s += flow_stats.auction_s;
      stats.smoothing_s += flow_stats.smoothing_s;
      stats.smoothing += flow_stats.smoothing;
      return flow;
    };
    search::TaskFlow flow = search();
    if (flow.solved) return flow;
    // A car's sampled layer may have left hand-off poses unjoined that its
    // lattice joins; searched again, the flow finds the ways it added, or
    // its message says what the lattice proved.
    const auto t0 = Clock::now();
    const search::LatticeJoins::Outcome joins =
        lattice_joins_.join(combined_.roadmap, spaces_, validator, scenario_.planner.prm.resolution, fleet, stop);
    stats.lattice_s += since(t0);
    stats.lattice_states += joins.states;
    if (joins.added) {
      staffed_.reopen(combined_.roadmap);
      staffed_.forbid_unstaffed(combined_.roadmap, combined_.anchor_vertices);
    }
    if (joins.searched) flow = search();
    return flow;
  }
  const baseline::FfrobSettings settings{.algorithm = scenario_.planner.search,
                                         .resolution = scenario_.planner.prm.resolution};
  const long searches_before = stats.ffrob.graph_searches;
  search::TaskFlow flow = baseline::plan_task_ffrob(combined_.roadmap, nodes, fleet, scenario_.agent_types, validator,
                                                    settings, stats.ffrob, stop);
  stats.motion_queries = stats.ffrob.motion_queries;
  stats.graph_searches += stats.ffrob.graph_searches - searches_before;
  // The baseline's paths stay as it found them (they avoid the robots then
  // standing, which the smoother does not know); only curves are written out.
  flow.roadmap_cost = flow.cost;
  search::write_subtask_paths(combined_.roadmap, flow.subtasks, spaces_, scenario_.planner.prm.resolution);
  if (!flow.solved) flow.message = "task '" + task.name + "': " + flow.message;
  return flow;
}

TaskPlan Planner::plan_task(const std::vector<scenario::Task>& tasks, int index, Method method, search::Fleet& fleet,
                            graph::EdgeValidator& validator, PlanStats& stats, const core::StopCondition& stop) {
  const auto t0 = Clock::now();
  const search::TaskNodes& nodes = add_nodes_for(tasks[index], index);
  const double auction_before = stats.auction_s;
  search::TaskFlow flow = task_flow(tasks[index], nodes, method, fleet, validator, stats, stop);
  // Task nodes and the search; the auction's share is counted apart.
  stats.search_s += since(t0) - (stats.auction_s - auction_before);
  TaskPlan plan;
  plan.task = index;
  plan.message = std::move(flow.message);
  if (!flow.solved) return plan;
  plan.status = Status::solved;
  plan.cost = flow.cost;
  plan.roadmap_cost = flow.roadmap_cost;
  plan.estimated_finish = flow.finish;
  plan.subtasks = std::move(flow.subtasks);
  return plan;
}

void Planner::write_carried_paths(TaskPlan& plan, const std::vector<std::vector<graph::VertexId>>& carried) const {
  if (carried.size() != plan.subtasks.size()) return;
  bool changed = false;
  for (std::size_t k = 0; k < carried.size(); ++k) {
    search::Subtask& s = plan.subtasks[k];
    if (carried[k] == s.vertices) continue;
    changed = true;
    const geometry::AgentType& type = scenario_.agent_types[s.type];
    s.planned_duration = s.duration;
    s.vertices = carried[k];
    s.duration = 0.0;
    for (std::size_t i = 1; i < s.vertices.size(); ++i)
      s.duration += geometry::motion_duration(type, combined_.roadmap.vertex(s.vertices[i - 1]).pose,
                                              combined_.roadmap.vertex(s.vertices[i]).pose);
  }
  if (!changed) return;
  // The same paths again for the subtasks kept: they are their vertices' poses (or curves).
  search::write_subtask_paths(combined_.roadmap, plan.subtasks, spaces_, scenario_.planner.prm.resolution);
  plan.planned_cost = plan.cost;
  plan.cost = 0.0;
  for (const auto& s : plan.subtasks) plan.cost += s.duration + (s.handoff ? s.handoff->cost : 0.0);
}

search::Fleet Planner::fleet_of(std::vector<std::string>& names) const {
  search::Fleet fleet;
  names.clear();
  for (const auto& robot : scenario_.robots) {
    const int type = scenario_.agent_type_index(robot.type);
    fleet.type.push_back(type);
    fleet.speed.push_back(scenario_.agent_types[type].speed);
    names.push_back(robot.name);
  }
  return fleet;
}

std::function<bool(TaskPlan&, search::Fleet&)> Planner::rebid_for(Method method,
                                                                  const std::vector<scenario::Task>& tasks,
                                                                  graph::EdgeValidator& validator, PlanStats& stats,
                                                                  const core::StopCondition& stop) {
  // The baseline assigns in task order, as the paper's does.
  if (method != Method::it || scenario_.planner.insertion != scenario::Insertion::regret) return {};
  return [this, &tasks, &validator, &stats, stop](TaskPlan& plan, search::Fleet& fleet) {
    const auto t0 = Clock::now();
    const search::AuctionOutcome outcome = search::run_auction(
        combined_.roadmap, plan.subtasks, fleet, validator, scenario_.planner.search, stop, tasks[plan.task].release);
    stats.auction_s += since(t0);
    stats.graph_searches += outcome.searches;
    if (outcome.staffed) plan.estimated_finish = outcome.finish;
    return outcome.staffed;
  };
}

PlanResult Planner::plan(const PlanRequest& request) {
  if (!built_.on) throw UsageError("Planner::plan: build() first");
  const std::vector<scenario::Task>& tasks = request.tasks.empty() ? scenario_.tasks : request.tasks;
  if (!request.tasks.empty()) {
    std::vector<scenario::Problem> problems = scenario::check_tasks(scenario_, tasks);
    std::erase_if(problems, [](const scenario::Problem& p) { return p.severity != scenario::Severity::error; });
    if (!problems.empty()) throw scenario::InvalidScenario(std::move(problems));
  }
  const core::StopCondition stop = request.stop.within(request.time_limit_s);

  PlanResult result;
  result.method = request.method;
  result.queried = tasks;
  result.stats = build_stats_;
  result.warnings = combined_.warnings;
  forget();
  std::vector<std::string> names;
  search::Fleet fleet = fleet_of(names);
  graph::EdgeValidator validator(spaces_, scenario_.planner.prm.resolution);
  schedule::Scheduler scheduler(combined_.roadmap, scenario_.agent_types, fleet.type, combined_.anchor_vertices,
                                scenario_.planner.prm.resolution, validator);
  if (request.method == Method::it)
    fleet.free_to_stand = [&scheduler](graph::VertexId v, int robot, double from, double stay) {
      return scheduler.free_to_stand(robot, v, from, stay);
    };
  task_nodes_.assign(tasks.size(), {});
  std::vector<std::string> task_names;
  for (const auto& task : tasks) task_names.push_back(task.name);
  // The baseline drives its paths as the paper's does.
  scheduler.set_detours(scenario_.planner.detours && request.method == Method::it);
  std::vector<double> releases;
  for (const auto& task : tasks) releases.push_back(task.release);
  scheduler.set_releases(releases);
  SchedulerCheckpoints checkpoints(scheduler, names);
  Coordinator coordinator(std::move(task_names), static_cast<int>(names.size()), checkpoints, request.progress);
  const auto plan_one = [&](int i, search::Fleet& f) {
    return plan_task(tasks, i, request.method, f, validator, result.stats, stop);
  };
  coordinator.set_rebid(rebid_for(request.method, tasks, validator, result.stats, stop));
  coordinator.set_releases(std::move(releases));
  for (TaskPlan& plan : coordinator.run(plan_one, fleet, stop, improvement_budget(request.method, tasks.size()))) {
    const Status s = plan.status;
    if (s == Status::infeasible || (s == Status::unscheduled && result.status == Status::solved)) result.status = s;
    result.tasks.push_back(std::move(plan));
  }
  if (coordinator.stopped()) result.status = *coordinator.stopped();
  for (TaskPlan& plan : result.tasks)
    if (plan.status == Status::solved) write_carried_paths(plan, scheduler.carried_of(plan.task));
  result.stats.schedule_s += coordinator.scheduling_s();
  result.schedule = scheduler.schedule();
  result.stats.schedule = scheduler.stats();
  result.stats.schedule.reorders = coordinator.reorders();
  result.stats.improvement = coordinator.improvement();
  result.stats.schedule_time_step = scheduler.time_step();
  result.stats.edge_checks = validator.checks();
  result.stats.roadmap_vertices = combined_.roadmap.num_vertices();
  result.stats.roadmap_edges = combined_.roadmap.num_edges();
  result.stats.makespan_bound = bound_for(result);
  return result;
}

}  // namespace itplan::planner
