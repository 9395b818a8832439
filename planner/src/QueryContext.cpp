#include <itplan/planner/Planner.hpp>
#include <itplan/planner/QueryContext.hpp>

#include <itplan/baseline/FfrobPlanner.hpp>
#include <itplan/core/Rng.hpp>
#include <itplan/geometry/Motion.hpp>
#include <itplan/graph/Prm.hpp>
#include <itplan/schedule/MakespanBound.hpp>
#include <itplan/search/Auction.hpp>
#include <itplan/search/PathSmoothing.hpp>

#include <algorithm>
#include <chrono>

namespace itplan::planner {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The interaction edges of closed placements, forbidden while a run plans
// (a closed dock's hand-offs are planned elsewhere), and allowed again after.
class ClosedPlacements {
 public:
  ClosedPlacements(graph::Roadmap& roadmap, const std::vector<int>& placements) : roadmap_(roadmap) {
    if (placements.empty()) return;
    for (const graph::Edge e : roadmap.edges()) {
      const graph::EdgeData& d = roadmap.edge(e);
      if (d.kind != graph::EdgeKind::interaction || d.forbidden) continue;
      if (std::find(placements.begin(), placements.end(), d.placement) == placements.end()) continue;
      roadmap.forbid(e);
      forbidden_.push_back(e);
    }
  }
  ClosedPlacements(const ClosedPlacements&) = delete;
  ClosedPlacements& operator=(const ClosedPlacements&) = delete;
  ~ClosedPlacements() {
    for (const graph::Edge e : forbidden_) roadmap_.allow(e);
  }

 private:
  graph::Roadmap& roadmap_;
  std::vector<graph::Edge> forbidden_;
};

}  // namespace

QueryContext::QueryContext(RoadmapLease lease, Method method) : lease_(std::move(lease)), method_(method) {
  BuiltRoadmap& b = *lease_;
  const scenario::Scenario& s = b.scenario;
  for (const auto& robot : s.robots) {
    const int type = s.agent_type_index(robot.type);
    fleet_.type.push_back(type);
    fleet_.speed.push_back(s.agent_types[type].speed);
    robot_names_.push_back(robot.name);
  }
  validator_ = std::make_unique<graph::EdgeValidator>(b.spaces, s.planner.prm.resolution);
  scheduler_ = std::make_unique<schedule::Scheduler>(b.combined.roadmap, s.agent_types, fleet_.type,
                                                     b.combined.anchor_vertices, s.planner.prm.resolution, *validator_);
  if (method_ == Method::it)
    fleet_.free_to_stand = [scheduler = scheduler_.get()](graph::VertexId v, int robot, double from, double stay) {
      return scheduler->free_to_stand(robot, v, from, stay);
    };
  // The baseline drives its paths as the paper's does.
  scheduler_->set_detours(s.planner.detours && method_ == Method::it);
}

void QueryContext::resize_tasks(std::size_t tasks) {
  lease_->task_nodes.resize(tasks);
  carriers_.resize(tasks);
}

void QueryContext::continue_from(int task, int robot, graph::VertexId at) {
  carriers_.at(static_cast<std::size_t>(task)) = Carrier{robot, at};
  lease_->task_nodes.at(static_cast<std::size_t>(task)) = {};
}

void QueryContext::start_afresh(int task) {
  carriers_.at(static_cast<std::size_t>(task)).reset();
  lease_->task_nodes.at(static_cast<std::size_t>(task)) = {};
}

bool QueryContext::renew_detached_nodes(int task) {
  search::TaskNodes& nodes = lease_->task_nodes.at(static_cast<std::size_t>(task));
  if (nodes.start == graph::kNone || !lease_->combined.roadmap.detached(nodes.start)) return false;
  nodes = {};
  return true;
}

std::vector<std::uint32_t> QueryContext::detach(const std::vector<graph::VertexId>& vertices) {
  graph::Roadmap& roadmap = lease_->combined.roadmap;
  roadmap.detach(vertices);
  std::vector<std::uint32_t> to = roadmap.compact();
  lease_->staffed.renumber(to);
  scheduler_->forget_all_distances();
  return to;
}

void QueryContext::check_every_motion() {
  BuiltRoadmap& b = *lease_;
  std::vector<const geometry::FreeSpace*> by_layer;
  for (const auto& space : b.spaces) by_layer.push_back(&space);
  eager_checks_ +=
      static_cast<long>(graph::check_motions(b.combined.roadmap, by_layer, b.scenario.planner.prm.resolution));
}

const search::TaskNodes& QueryContext::add_nodes_for(const scenario::Task& task, int index) {
  BuiltRoadmap& b = *lease_;
  // The same poses for both methods: the rng depends on the seed and the task only.
  core::Rng rng(core::derive_seed(b.seed, core::SeedStream::task_poses, static_cast<std::uint64_t>(index)));
  // A task's nodes are added when it is first planned: they join its poses
  // to the layers, which later searches may use, so the order counts.
  search::TaskNodes& nodes = b.task_nodes[static_cast<std::size_t>(index)];
  if (nodes.start != graph::kNone) return nodes;
  const auto k = static_cast<std::size_t>(b.scenario.planner.prm.k);
  const auto& carrier = carriers_.at(static_cast<std::size_t>(index));
  nodes = carrier ? search::add_continuation_nodes(b.combined.roadmap, index, carrier->at, task, b.scenario.agent_types,
                                                   b.spaces, b.combined.layers, k, rng)
                  : search::add_task_nodes(b.combined.roadmap, index, task, b.scenario.agent_types, b.spaces,
                                           b.combined.layers, k, rng);
  return nodes;
}

search::TaskFlow QueryContext::task_flow(const scenario::Task& task, const search::TaskNodes& nodes,
                                         search::Fleet& fleet, PlanStats& stats, const core::StopCondition& stop) {
  BuiltRoadmap& b = *lease_;
  const scenario::PlannerSettings& settings = b.scenario.planner;
  if (method_ == Method::it) {
    // Only where a robot can go: a layer component without a robot of its
    // type carries no subtask.
    b.staffed.forbid_unstaffed(b.combined.roadmap, b.combined.anchor_vertices);
    const search::TaskFlowQuery query{
        .task = &task,
        .nodes = &nodes,
        .types = &b.scenario.agent_types,
        .algorithm = settings.search,
        .payload_speed = b.payload_speed,
        .spaces = &b.spaces,
        .resolution = settings.prm.resolution,
        .smoothing_seed = core::derive_seed(b.seed, core::SeedStream::path_smoothing,
                                            static_cast<std::uint64_t>(b.combined.roadmap.vertex(nodes.start).task)),
        .smoothing = settings.smoothing,
        .samples = settings.prm.samples,
        .lattice = &b.lattice_joins,
        .templates = &b.scenario.templates,
        .first_carrier = carrier_of(b.combined.roadmap.vertex(nodes.start).task)};
    const auto search = [&] {
      search::TaskFlowStats flow_stats;
      search::TaskFlow flow = search::plan_task_flow(b.combined.roadmap, query, fleet, *validator_, flow_stats, stop);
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
        b.lattice_joins.join(b.combined.roadmap, b.spaces, *validator_, settings.prm.resolution, fleet, stop);
    stats.lattice_s += since(t0);
    stats.lattice_states += joins.states;
    if (joins.added) {
      b.staffed.reopen(b.combined.roadmap);
      b.staffed.forbid_unstaffed(b.combined.roadmap, b.combined.anchor_vertices);
    }
    if (joins.searched) flow = search();
    return flow;
  }
  const baseline::FfrobSettings ffrob{.algorithm = settings.search, .resolution = settings.prm.resolution};
  const long searches_before = stats.ffrob.graph_searches;
  search::TaskFlow flow = baseline::plan_task_ffrob(b.combined.roadmap, nodes, fleet, b.scenario.agent_types,
                                                    *validator_, ffrob, stats.ffrob, stop);
  stats.motion_queries = stats.ffrob.motion_queries;
  stats.graph_searches += stats.ffrob.graph_searches - searches_before;
  // The baseline's paths stay as it found them (they avoid the robots then
  // standing, which the smoother does not know); only curves are written out.
  flow.roadmap_cost = flow.cost;
  search::write_subtask_paths(b.combined.roadmap, flow.subtasks, b.spaces, settings.prm.resolution);
  if (!flow.solved) flow.message = "task '" + task.name + "': " + flow.message;
  return flow;
}

TaskPlan QueryContext::plan_task(const std::vector<scenario::Task>& tasks, int index, search::Fleet& fleet,
                                 PlanStats& stats, const core::StopCondition& stop) {
  const auto t0 = Clock::now();
  const search::TaskNodes& nodes = add_nodes_for(tasks[index], index);
  const double auction_before = stats.auction_s, smoothing_before = stats.smoothing_s;
  search::TaskFlow flow = task_flow(tasks[index], nodes, fleet, stats, stop);
  // Task nodes and the search; the auction's and the smoothing's shares are
  // counted apart (planning_s adds all three).
  stats.search_s += since(t0) - (stats.auction_s - auction_before) - (stats.smoothing_s - smoothing_before);
  TaskPlan plan;
  plan.task = index;
  plan.message = std::move(flow.message);
  if (!flow.solved && carrier_of(index) >= 0) {
    // Not proven: the search went on from one robot at one place.
    plan.status = Status::unscheduled;
    plan.message = "task '" + tasks[index].name + "': no way on found for its payload from robot " +
                   robot_names_[static_cast<std::size_t>(carrier_of(index))] + ", where it stands";
  }
  if (!flow.solved) return plan;
  plan.status = Status::solved;
  plan.cost = flow.cost;
  plan.roadmap_cost = flow.roadmap_cost;
  plan.estimated_finish = flow.finish;
  plan.subtasks = std::move(flow.subtasks);
  return plan;
}

Coordinator::Rebid QueryContext::rebid_for(const std::vector<scenario::Task>& tasks, PlanStats& stats,
                                           const core::StopCondition& stop) {
  const scenario::PlannerSettings& settings = lease_->scenario.planner;
  // The baseline assigns in task order, as the paper's does.
  if (method_ != Method::it || settings.insertion != scenario::Insertion::regret) return {};
  return [this, &tasks, &stats, stop](TaskPlan& plan, search::Fleet& fleet) {
    const auto t0 = Clock::now();
    const search::AuctionOutcome outcome =
        search::run_auction(lease_->combined.roadmap, plan.subtasks, fleet, *validator_,
                            lease_->scenario.planner.search, stop, tasks[plan.task].release);
    stats.auction_s += since(t0);
    stats.graph_searches += outcome.searches;
    if (outcome.staffed) plan.estimated_finish = outcome.finish;
    return outcome.staffed;
  };
}

void QueryContext::write_carried_paths(TaskPlan& plan) const {
  const BuiltRoadmap& b = *lease_;
  const std::vector<std::vector<graph::VertexId>> carried = scheduler_->carried_of(plan.task);
  if (carried.size() != plan.subtasks.size()) return;
  bool changed = false;
  for (std::size_t k = 0; k < carried.size(); ++k) {
    search::Subtask& s = plan.subtasks[k];
    if (carried[k] == s.vertices) continue;
    changed = true;
    const geometry::AgentType& type = b.scenario.agent_types[s.type];
    s.planned_duration = s.duration;
    s.vertices = carried[k];
    s.duration = 0.0;
    for (std::size_t i = 1; i < s.vertices.size(); ++i)
      s.duration += geometry::motion_duration(type, b.combined.roadmap.vertex(s.vertices[i - 1]).pose,
                                              b.combined.roadmap.vertex(s.vertices[i]).pose);
  }
  if (!changed) return;
  // The same paths again for the subtasks kept: they are their vertices' poses (or curves).
  search::write_subtask_paths(b.combined.roadmap, plan.subtasks, b.spaces, b.scenario.planner.prm.resolution);
  plan.planned_cost = plan.cost;
  plan.cost = 0.0;
  for (const auto& s : plan.subtasks) plan.cost += s.duration + (s.handoff ? s.handoff->cost : 0.0);
}

CoordinatedOutcome QueryContext::coordinate(CoordinatedRun run, PlanStats& stats, const core::StopCondition& stop) {
  const std::vector<scenario::Task>& tasks = *run.tasks;
  std::vector<double> releases;
  for (const auto& t : tasks) releases.push_back(t.release);
  scheduler_->set_releases(std::move(releases));
  std::vector<std::string> names;
  std::vector<double> run_releases;
  for (const int id : run.ids) {
    names.push_back(tasks[id].name);
    run_releases.push_back(tasks[id].release);
  }
  SchedulerCheckpoints checkpoints(*scheduler_, robot_names_, run.ids);
  CoordinatorOptions options;
  options.progress = std::move(run.progress);
  options.improvement_iterations = run.improvement_iterations;
  options.unavailable = std::move(run.unavailable);
  options.reserved = std::move(run.reserved);
  ClosedPlacements closed(lease_->combined.roadmap, run.closed);
  if (Coordinator::Rebid rebid = rebid_for(tasks, stats, stop))
    options.regret = RegretOptions{std::move(rebid), std::move(run_releases), std::move(run.flows)};
  Coordinator coordinator(std::move(names), static_cast<int>(robot_names_.size()), checkpoints, std::move(options));
  const auto plan_one = [&](int i, search::Fleet& fleet) { return plan_task(tasks, run.ids[i], fleet, stats, stop); };

  CoordinatedOutcome out;
  out.plans = coordinator.run(plan_one, fleet_, stop);
  stats.schedule_s += coordinator.scheduling_s();
  for (std::size_t i = 0; i < out.plans.size(); ++i) {
    TaskPlan& plan = out.plans[i];
    plan.task = run.ids[i];
    out.given.push_back(plan.subtasks);
    if (plan.status == Status::solved) write_carried_paths(plan);
  }
  out.flows = coordinator.flows();
  out.order = coordinator.order();
  out.checkpoints = checkpoints.checkpoints();
  out.reorders = coordinator.reorders();
  out.improvement = coordinator.improvement();
  return out;
}

void QueryContext::write_figures(PlanResult& result, long reorders) const {
  const BuiltRoadmap& b = *lease_;
  result.method = method_;
  result.schedule = scheduler_->schedule();
  result.stats.schedule = scheduler_->stats();
  result.stats.schedule.reorders = reorders;
  result.stats.schedule_time_step = scheduler_->time_step();
  result.stats.edge_checks = validator_->checks() + eager_checks_;
  result.stats.roadmap_vertices = b.combined.roadmap.num_vertices();
  result.stats.roadmap_edges = b.combined.roadmap.num_edges();
  result.warnings = b.combined.warnings;
}

schedule::MakespanBound QueryContext::bound_for(const PlanResult& result) const {
  const BuiltRoadmap& b = *lease_;
  schedule::BoundFleet fleet;
  for (const auto& robot : b.scenario.robots) {
    fleet.type.push_back(b.scenario.agent_type_index(robot.type));
    fleet.start.push_back(robot.start);
  }
  // Over the tasks the makespan covers: those scheduled.
  std::vector<scenario::Task> scheduled;
  for (const TaskPlan& plan : result.tasks)
    if (plan.status == Status::solved) scheduled.push_back(result.queried[plan.task]);
  return schedule::makespan_lower_bound(b.combined.roadmap, b.scenario.agent_types, b.spaces, fleet, scheduled);
}

Status overall_status(const std::vector<TaskPlan>& tasks) {
  const auto any = [&](Status s) {
    return std::any_of(tasks.begin(), tasks.end(), [s](const TaskPlan& p) { return p.status == s; });
  };
  for (const TaskPlan& p : tasks)
    if (p.status == Status::timeout || p.status == Status::cancelled) return p.status;
  for (const Status s : {Status::stranded, Status::infeasible, Status::unscheduled, Status::pending})
    if (any(s)) return s;
  return Status::solved;
}

}  // namespace itplan::planner
