#include <itplan/search/ItPlanner.hpp>

#include <itplan/graph/Components.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace itplan::search {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Auction failures lead to a new search without the failed option; this many at most.
constexpr int kMaxStaffingRetries = 64;

std::string names(const std::vector<int>& types, const std::vector<geometry::AgentType>& all) {
  std::string out;
  for (const int t : types) out += (out.empty() ? "" : ", ") + all[t].name;
  return out.empty() ? "none" : out;
}

}  // namespace

const char* to_string(Status status) {
  switch (status) {
    case Status::solved: return "solved";
    case Status::infeasible: return "infeasible";
    case Status::timeout: return "timeout";
  }
  return "unknown";
}

const char* to_string(Method method) { return method == Method::it ? "it" : "tmp"; }

std::optional<Method> method_from_string(const std::string& name) {
  if (name == "it") return Method::it;
  if (name == "tmp") return Method::tmp;
  return std::nullopt;
}

ItPlanner::ItPlanner(const Scenario& scenario, const std::vector<geometry::FreeSpace>& spaces, std::uint64_t seed)
    : scenario_(scenario), spaces_(spaces), seed_(seed) {
  if (spaces.size() != scenario.agent_types.size())
    throw std::invalid_argument("ItPlanner: one free space per agent type is needed");
  for (std::size_t i = 0; i < scenario.placements.size(); ++i) {
    if (!scenario.placements[i].pose)
      throw std::invalid_argument("ItPlanner: placements[" + std::to_string(i) +
                                  "] has no pose; resolve automatic placements first");
    if (!scenario.find_template(scenario.placements[i].template_name))
      throw std::invalid_argument("ItPlanner: placements[" + std::to_string(i) + "] names an unknown template");
  }
  for (const auto& r : scenario.robots) {
    if (!scenario.find_agent_type(r.type))
      throw std::invalid_argument("ItPlanner: robot '" + r.name + "' has an unknown agent type; check_scenario first");
  }
}

Status ItPlanner::setup(const geometry::StopCondition& stop) {
  ready_ = false;
  try {
    build(stop);
  } catch (const geometry::TimeLimitReached&) {
    return Status::timeout;
  }
  as_built_ = combined_.roadmap.mark();
  ready_ = true;
  return Status::solved;
}

void ItPlanner::forget() {
  if (!ready_) return;
  combined_.roadmap.rewind(as_built_);
  task_nodes_.clear();
}

void ItPlanner::build(const geometry::StopCondition& stop) {
  auto t0 = Clock::now();
  built_.clear();
  for (std::size_t t = 0; t < scenario_.templates.size(); ++t) {
    stop.check();
    geometry::Rng rng(geometry::derive_seed(seed_, 2000 + t));
    built_.push_back(templates::build_template(scenario_.templates[t], scenario_.agent_types,
                                               scenario_.planner.templates.template_samples, scenario_.planner.prm,
                                               rng));
  }
  setup_stats_.templates_s = since(t0);

  t0 = Clock::now();
  templates::CombinedRoadmapInput in;
  in.types = &scenario_.agent_types;
  in.spaces = &spaces_;
  in.templates = &built_;
  for (const auto& p : scenario_.placements) in.placements.push_back({scenario_.template_index(p.template_name), *p.pose});
  for (const auto& r : scenario_.robots) in.seeds.push_back({scenario_.agent_type_index(r.type), r.start});
  in.prm = scenario_.planner.prm;
  in.seed = seed_;
  in.stop = stop;
  combined_ = templates::build_combined_roadmap(in);
  setup_stats_.roadmaps_s = since(t0);

  // For an admissible, consistent heuristic: the payload cannot move faster
  // than the fastest type drives, nor jump farther at a hand-off than its cost
  // allows; a free hand-off that jumps leaves no bound.
  double speed = 0.0;
  for (const auto& t : scenario_.agent_types) speed = std::max(speed, t.speed);
  payload_speed_ = speed;
  const graph::Roadmap& roadmap = combined_.roadmap;
  for (const graph::Edge e : roadmap.edges()) {
    const auto& d = roadmap.edge(e);
    if (d.kind != graph::EdgeKind::interaction) continue;
    const auto& a = roadmap.vertex(roadmap.source(e)).pose;
    const auto& b = roadmap.vertex(roadmap.target(e)).pose;
    const double jump = std::hypot(a.x - b.x, a.y - b.y);
    if (d.weight > 0.0 && payload_speed_) payload_speed_ = std::max(*payload_speed_, jump / d.weight);
    else if (d.weight <= 0.0 && jump > 0.0) payload_speed_.reset();
  }
}

void ItPlanner::forbid_unreachable_components() {
  // Only where a robot can go: a layer's component without a robot of its
  // type carries no subtask, so no task or interaction edge may enter or leave it.
  graph::Roadmap& roadmap = combined_.roadmap;
  const std::vector<graph::VertexId> component = graph::motion_components(roadmap);
  std::vector<char> staffed(roadmap.num_vertices(), 0);
  for (const auto v : combined_.seed_vertices) staffed[component[v]] = 1;
  auto dead = [&](graph::VertexId v) { return roadmap.vertex(v).layer >= 0 && !staffed[component[v]]; };
  std::vector<graph::Edge> doomed;
  for (const graph::Edge e : roadmap.edges()) {
    if (roadmap.edge(e).kind == graph::EdgeKind::motion || roadmap.edge(e).forbidden) continue;
    if (dead(roadmap.source(e)) || dead(roadmap.target(e))) doomed.push_back(e);
  }
  for (const auto& e : doomed) roadmap.forbid(e);
}

std::string ItPlanner::why_infeasible(const TaskNodes& nodes, const Task& task) const {
  const auto& types = scenario_.agent_types;
  std::ostringstream s;
  s << "task '" << task.name << "': ";
  if (nodes.start_types.empty()) {
    s << "no agent type can stand within " << task.radius << " m of its start (" << task.start.x() << ", "
      << task.start.y() << ")";
    return s.str();
  }
  if (nodes.goal_types.empty()) {
    s << "no agent type can stand within " << task.radius << " m of its goal (" << task.goal.x() << ", "
      << task.goal.y() << ")";
    return s.str();
  }
  std::vector<int> unstaffed;
  for (std::size_t t = 0; t < types.size(); ++t) {
    const bool has_robot = std::any_of(scenario_.robots.begin(), scenario_.robots.end(),
                                       [&](const Robot& r) { return r.type == types[t].name; });
    if (!has_robot) unstaffed.push_back(static_cast<int>(t));
  }
  s << "no chain of roadmaps and hand-offs that robots can reach joins its start to its goal (types at the start: "
    << names(nodes.start_types, types) << "; at the goal: " << names(nodes.goal_types, types)
    << "; types without robots: " << names(unstaffed, types) << ")";
  return s.str();
}

const TaskNodes& ItPlanner::add_nodes_for(int index) {
  // The same poses for both methods: the rng depends on the seed and the task only.
  geometry::Rng rng(geometry::derive_seed(seed_, 5000 + index));
  task_nodes_.push_back(add_task_nodes(combined_.roadmap, index, scenario_.tasks[index], scenario_.agent_types,
                                       spaces_, combined_.layers,
                                       static_cast<std::size_t>(scenario_.planner.prm.k), rng));
  return task_nodes_.back();
}

TaskPlan ItPlanner::solve_task_ffrob(int index, const Fleet& fleet, EdgeValidator& validator, PlanStats& stats,
                                     const geometry::StopCondition& stop) {
  const auto t0 = Clock::now();
  const TaskNodes& nodes = add_nodes_for(index);
  const tmp::FfrobSettings settings{.algorithm = scenario_.planner.search,
                                    .resolution = scenario_.planner.prm.resolution};
  const long searches_before = stats.ffrob.graph_searches;
  tmp::FfrobTaskPlan found = tmp::plan_task_ffrob(combined_.roadmap, nodes, fleet, scenario_.agent_types, validator,
                                                  settings, stats.ffrob, stop);
  stats.search_s += since(t0);
  stats.motion_queries = stats.ffrob.motion_queries;
  stats.lazy_searches += stats.ffrob.graph_searches - searches_before;
  TaskPlan plan;
  plan.task = index;
  if (!found.solved) {
    plan.message = "task '" + scenario_.tasks[index].name + "': " + found.message;
    return plan;
  }
  plan.status = Status::solved;
  plan.cost = found.cost;
  plan.estimated_finish = found.finish;
  plan.subtasks = std::move(found.subtasks);
  return plan;
}

TaskPlan ItPlanner::solve_task(int index, Fleet& fleet, EdgeValidator& validator, PlanStats& stats,
                               const geometry::StopCondition& stop) {
  const Task& task = scenario_.tasks[index];
  graph::Roadmap& roadmap = combined_.roadmap;
  auto t0 = Clock::now();
  const TaskNodes& nodes = add_nodes_for(index);
  forbid_unreachable_components();

  Heuristic heuristic;
  if (payload_speed_) {
    heuristic = [&roadmap, &task, speed = *payload_speed_](graph::VertexId v) {
      const auto& data = roadmap.vertex(v);
      if (data.layer < 0) return 0.0;
      const double d = std::sqrt((data.pose.x - task.goal.x()) * (data.pose.x - task.goal.x()) + (data.pose.y - task.goal.y()) * (data.pose.y - task.goal.y())) - task.radius;
      return std::max(0.0, d) / speed;
    };
  }

  TaskPlan plan;
  plan.task = index;
  // Options taken out for this task's staffing only; later tasks may staff them.
  std::vector<graph::Edge> taken_out;
  struct Restore {
    graph::Roadmap& roadmap;
    std::vector<graph::Edge>& edges;
    ~Restore() {
      for (const auto& e : edges) roadmap.allow(e);
    }
  } restore{roadmap, taken_out};
  for (int attempt = 0; attempt <= kMaxStaffingRetries; ++attempt) {
    t0 = Clock::now();
    const Path path = lazy_shortest_path(roadmap, nodes.start, nodes.goal, validator, scenario_.planner.search,
                                         heuristic, {}, stop);
    ++stats.motion_queries;
    stats.lazy_searches += path.searches;
    stats.search_s += since(t0);
    if (!path.found) {
      plan.message = why_infeasible(nodes, task);
      return plan;
    }
    t0 = Clock::now();
    std::vector<Subtask> subtasks = decompose(roadmap, path);
    const AuctionOutcome outcome = run_auction(roadmap, subtasks, fleet, validator, scenario_.planner.search, stop);
    stats.lazy_searches += outcome.searches;
    stats.auction_s += since(t0);
    if (outcome.staffed) {
      plan.status = Status::solved;
      plan.cost = path.cost;
      plan.estimated_finish = outcome.finish;
      plan.subtasks = std::move(subtasks);
      return plan;
    }
    // No robot can reach that subtask: search again without that option.
    roadmap.forbid(subtasks[outcome.unstaffed].entry);
    taken_out.push_back(subtasks[outcome.unstaffed].entry);
  }
  plan.message = "task '" + task.name + "': no robots could be found for the subtasks of " +
                 std::to_string(kMaxStaffingRetries) + " task flows in a row";
  return plan;
}

PlanResult ItPlanner::solve(const geometry::StopCondition& stop, Method method) {
  PlanResult result;
  result.method = method;
  result.stats = setup_stats_;
  result.warnings = combined_.warnings;
  auto out_of_time = [&](std::size_t from) {
    for (std::size_t i = from; i < scenario_.tasks.size(); ++i) {
      TaskPlan timed_out;
      timed_out.task = static_cast<int>(i);
      timed_out.status = Status::timeout;
      timed_out.message = "task '" + scenario_.tasks[i].name + "': the time limit ran out before it was planned";
      result.tasks.push_back(std::move(timed_out));
    }
    result.status = Status::timeout;
  };
  if (!ready_) {
    out_of_time(0);
    return result;
  }
  forget();
  Fleet fleet;
  std::vector<std::string> names;
  for (std::size_t r = 0; r < scenario_.robots.size(); ++r) {
    const int type = scenario_.agent_type_index(scenario_.robots[r].type);
    fleet.type.push_back(type);
    fleet.speed.push_back(scenario_.agent_types[type].speed);
    names.push_back(scenario_.robots[r].name);
  }
  EdgeValidator validator(spaces_, scenario_.planner.prm.resolution);
  Scheduler scheduler(combined_.roadmap, scenario_.agent_types, fleet.type, combined_.seed_vertices,
                      scenario_.planner.prm.resolution, validator);
  for (std::size_t i = 0; i < scenario_.tasks.size(); ++i) {
    fleet.at.clear();
    fleet.free_at.clear();
    for (std::size_t r = 0; r < scenario_.robots.size(); ++r) {
      fleet.at.push_back(scheduler.parked_at(static_cast<int>(r)));
      fleet.free_at.push_back(scheduler.free_at(static_cast<int>(r)));
    }
    try {
      TaskPlan plan = method == Method::it
                          ? solve_task(static_cast<int>(i), fleet, validator, result.stats, stop)
                          : solve_task_ffrob(static_cast<int>(i), fleet, validator, result.stats, stop);
      if (plan.status == Status::solved) {
        const auto t0 = Clock::now();
        const auto failure = scheduler.add_task(static_cast<int>(i), plan.subtasks, names, stop);
        result.stats.schedule_s += since(t0);
        if (failure) {
          plan.status = Status::infeasible;
          plan.message = "task '" + scenario_.tasks[i].name + "': " + *failure;
          plan.subtasks.clear();
        }
      }
      if (plan.status != Status::solved) result.status = Status::infeasible;
      result.tasks.push_back(std::move(plan));
    } catch (const geometry::TimeLimitReached&) {
      out_of_time(i);
      break;
    }
  }
  result.schedule = scheduler.schedule();
  result.stats.schedule = scheduler.stats();
  result.stats.schedule_time_step = scheduler.time_step();
  result.stats.edge_checks = validator.checks();
  result.stats.roadmap_vertices = combined_.roadmap.num_vertices();
  result.stats.roadmap_edges = combined_.roadmap.num_edges();
  return result;
}

}  // namespace itplan::search
