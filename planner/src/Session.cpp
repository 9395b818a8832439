#include <itplan/planner/Session.hpp>

#include <itplan/Error.hpp>
#include <itplan/core/Numbers.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include <algorithm>
#include <chrono>
#include <limits>
#include <set>

namespace itplan::planner {
namespace {

constexpr double kEps = 1e-9;
// Tasks not yet begun that a replanning plans again, at most (the latest
// scheduled), besides the new ones.
constexpr std::size_t kReplanWindow = 8;

// When `after` (which extends `before`) first moves beyond `before`'s end;
// infinity when it only waits there.
double first_motion_after(const schedule::Trajectory& before, const schedule::Trajectory& after) {
  const auto& p = after.points();
  for (std::size_t j = 1; j < p.size(); ++j)
    if (p[j].t > before.end_time() + kEps && !(p[j].pose == p[j - 1].pose)) return p[j - 1].t;
  return std::numeric_limits<double>::infinity();
}

// When the motion under way at `t` ends (t itself when the robot stands then).
double motion_end(const schedule::Trajectory& trajectory, double t) {
  const auto& p = trajectory.points();
  const auto moves = [&](std::size_t j) { return !(p[j].pose == p[j - 1].pose); };
  std::size_t j = 1;
  while (j < p.size() && !(p[j - 1].t < t && t < p[j].t)) ++j;
  if (j >= p.size() || !moves(j)) return t;
  while (j + 1 < p.size() && moves(j + 1)) ++j;
  return p[j].t;
}

// Whether both trajectories hold the same poses up to `until`: equal at
// every point of either, they are equal in between.
bool same_until(const schedule::Trajectory& a, const schedule::Trajectory& b, double until) {
  for (const auto* trajectory : {&a, &b})
    for (const auto& point : trajectory->points()) {
      const double t = std::min(point.t, until);
      if (!(a.at(t) == b.at(t))) return false;
      if (point.t >= until) break;
    }
  return true;
}

// The schedule without the pickup of a payload that goes on from the robot
// it is on (Session::merge_done): that robot has had it since its hand-off.
schedule::Schedule without_second_pickups(schedule::Schedule schedule) {
  std::set<int> seen;
  std::erase_if(schedule.events, [&](const schedule::ScheduleEvent& e) {
    return !seen.insert(e.task).second && e.kind == schedule::EventKind::pickup;
  });
  return schedule;
}

// A task the session has but has not (or not yet) committed to.
TaskPlan not_begun(int task, const std::string& name, double clock) {
  TaskPlan plan;
  plan.task = task;
  plan.status = Status::pending;
  plan.message = "task '" + name + "': not begun by t = " + core::number_text(clock) + " s";
  return plan;
}

}  // namespace

Session::Session(Planner& planner, Method method) : context_(planner.lease(RoadmapLease::OnReturn::forget), method) {
  // Every motion checked now, once, rather than by the flow searches of the
  // first arrivals in each region, each re-searching the roadmap per invalid
  // motion it finds (a dozen searches, 60 ms, at 250 robots; all 256,000
  // motions take 0.17 s here).
  context_.check_every_motion();
  checkpoints_.push_back(context_.scheduler().save());
  const std::size_t robots = context_.robot_names().size();
  down_until_.resize(robots);
  down_since_.assign(robots, 0.0);
  unavailable_.assign(robots, 0);
  stats_ = context_.built().build_stats;
  rebuild_plan();
}

bool Session::committed(int task) const {
  const auto end = order_.begin() + static_cast<std::ptrdiff_t>(committed_);
  return std::find(order_.begin(), end, task) != end;
}

std::vector<char> Session::begun(double now) const {
  std::vector<char> begun(checkpoints_.size() - 1, 0);
  for (std::size_t k = 0; k < begun.size(); ++k) {
    const auto& before = checkpoints_[k];
    const auto& after = checkpoints_[k + 1];
    const int task = order_[committed_ + k];
    // A payload that goes on from the robot it is on is on its way.
    begun[k] = carrier_[task] >= 0 ||
               std::any_of(after.events.begin(), after.events.end(),
                           [&](const schedule::ScheduleEvent& e) { return e.task == task && e.time <= now; });
    for (std::size_t r = 0; r < after.trajectories.size() && !begun[k]; ++r)
      begun[k] = first_motion_after(before.trajectories[r], after.trajectories[r]) < now;
  }
  return begun;
}

void Session::check_clock(double now) const {
  if (!(now >= 0.0) || !(now <= scenario::ScenarioLimits::max_time))
    throw UsageError("Session: expected a clock from 0 to " + core::number_text(scenario::ScenarioLimits::max_time) +
                     " s, found " + core::number_text(now));
  if (now < clock_)
    throw UsageError("Session: the clock moves forward only; " + core::number_text(now) + " s is before the clock, " +
                     core::number_text(clock_) + " s");
}

void Session::advance(double now) {
  check_clock(now);
  if (commit(now)) replan({});
}

bool Session::commit(double now, double keep_from) {
  // A task's legs begin no earlier than the clock of the replanning that
  // planned it, and are never planned before it again: the motions that
  // ended before the earliest such clock of the tasks not committed (and
  // before the clock, for the legs to come) can meet none of them.
  double horizon = std::min(clock_, keep_from);
  for (std::size_t k = committed_; k < order_.size(); ++k) horizon = std::min(horizon, planned_at_[order_[k]]);
  context_.scheduler().forget_before(horizon);
  detach_task_nodes();
  move_out_past(horizon);
  clock_ = std::max(clock_, now);
  const std::vector<char> begun = this->begun(clock_);
  const auto last = std::find(begun.rbegin(), begun.rend(), 1);
  if (last == begun.rend()) return false;
  const std::size_t end = begun.size() - static_cast<std::size_t>(last - begun.rbegin());  // after the last begun
  const auto first_idle = std::find(begun.begin(), begun.begin() + static_cast<std::ptrdiff_t>(end), 0);
  if (first_idle != begun.begin() + static_cast<std::ptrdiff_t>(end) &&
      commit_without_idle(begun, static_cast<std::size_t>(first_idle - begun.begin()), end))
    return true;
  retire(committed_, committed_ + end);
  committed_ += end;
  checkpoints_.erase(checkpoints_.begin(), checkpoints_.begin() + static_cast<std::ptrdiff_t>(end));
  return false;
}

bool Session::commit_without_idle(const std::vector<char>& begun, std::size_t from, std::size_t end) {
  // The begun tasks after `from` scheduled again as they were, without the
  // idle ones among them: kept when no robot's past (to the end of the
  // motion it is on) changes; else the idle ones stay committed too.
  const schedule::Scheduler::Snapshot& was = checkpoints_[end];
  context_.scheduler().restore(checkpoints_[from]);
  std::vector<int> idle, kept;
  for (std::size_t k = from; k < end; ++k) (begun[k] ? kept : idle).push_back(order_[committed_ + k]);
  bool same = true;
  for (const int task : kept)
    same = same && !context_.scheduler().add_task(task, scheduled_[task], context_.robot_names(), {}).has_value();
  const schedule::Scheduler::Snapshot now = context_.scheduler().save();
  for (std::size_t r = 0; r < now.trajectories.size() && same; ++r)
    same = same_until(was.trajectories[r], now.trajectories[r], motion_end(was.trajectories[r], clock_));
  for (const auto& e : was.events)
    same = same && (e.time > clock_ || std::find_if(now.events.begin(), now.events.end(), [&](const auto& f) {
                                         return f.task == e.task && f.kind == e.kind && f.time == e.time;
                                       }) != now.events.end());
  context_.scheduler().restore(checkpoints_.back());
  if (!same) return false;
  // Scheduled again, a begun task may go round others where it did not
  // before, or no longer: its paths are those of the new schedule.
  context_.scheduler().restore(now);
  for (const int task : kept) {
    TaskPlan& plan = plan_.tasks[task];
    unmerge_done(plan);
    plan.subtasks = scheduled_[task];
    if (plan.planned_cost) plan.cost = *plan.planned_cost;
    plan.planned_cost.reset();
    context_.write_carried_paths(plan);
    merge_done(plan);
  }
  // Committed: everything before `from` and the begun ones; the idle ones
  // come first among the tasks to plan, which replan() schedules again.
  std::vector<int> rest(idle);
  rest.insert(rest.end(), order_.begin() + static_cast<std::ptrdiff_t>(committed_ + end), order_.end());
  std::copy(kept.begin(), kept.end(), order_.begin() + static_cast<std::ptrdiff_t>(committed_ + from));
  retire(committed_, committed_ + from + kept.size());
  committed_ += from + kept.size();
  std::copy(rest.begin(), rest.end(), order_.begin() + static_cast<std::ptrdiff_t>(committed_));
  checkpoints_ = {now};
  return true;
}

void Session::retire(std::size_t from, std::size_t to) {
  for (std::size_t k = from; k < to; ++k) {
    const int task = order_[k];
    context_.scheduler().forget_distances_of(scheduled_[task]);
    // Its plan stays in plan_.tasks; the copies to search and schedule it
    // again with (paths of hundreds of poses) are not wanted.
    flows_[task].reset();
    std::vector<search::Subtask>().swap(scheduled_[task]);
    carrier_[task] = -1;  // committed: its carrier is one of its robots like any other
    const search::TaskNodes& nodes = context_.built().task_nodes[static_cast<std::size_t>(task)];
    for (graph::VertexId v = nodes.start; nodes.start != graph::kNone && v < nodes.end; ++v)
      retired_nodes_.push_back(v);
  }
}

void Session::move_out_past(double horizon) {
  // Most commits move nothing: the live schedule is copied only when some will go.
  if (!past_.worth_moving(horizon, checkpoints_.front())) return;
  std::vector<char> committed(plan_.queried.size(), 0);
  for (std::size_t k = 0; k < committed_; ++k) committed[order_[k]] = 1;
  schedule::Scheduler::Snapshot live = context_.scheduler().save();
  std::vector<schedule::Scheduler::Snapshot*> snapshots;
  for (auto& checkpoint : checkpoints_) snapshots.push_back(&checkpoint);
  snapshots.push_back(&live);
  if (past_.move_out(horizon, committed, snapshots)) context_.scheduler().restore(std::move(live));
}

void Session::detach_task_nodes() {
  // Each task adds some 20 vertices and 330 edges to the layers, which
  // every search then passes (a day of 960 tasks triples the roadmap); a
  // detach rescans the roadmap's edges, so it waits for an eighth of the
  // vertices still attached: a few edges' work for each vertex detached.
  const std::size_t vertices = context_.built().combined.roadmap.num_vertices();
  if (retired_nodes_.size() < std::max<std::size_t>(64, (vertices - detached_count_) / 8)) return;
  std::vector<char> kept(vertices, 0);
  for (const auto& checkpoint : checkpoints_)
    for (const graph::VertexId v : checkpoint.parked)
      if (v != graph::kNone) kept.at(v) = 1;
  const auto keep_path = [&](const std::vector<search::Subtask>& subtasks) {
    for (const auto& subtask : subtasks)
      for (const graph::VertexId v : subtask.vertices) kept.at(v) = 1;
  };
  for (std::size_t k = committed_; k < order_.size(); ++k) {
    const int task = order_[k];
    keep_path(scheduled_[task]);
    if (flows_[task]) keep_path(flows_[task]->subtasks);
  }
  std::vector<graph::VertexId> detach, wait;
  for (const graph::VertexId v : retired_nodes_) (kept[v] ? wait : detach).push_back(v);
  retired_nodes_ = std::move(wait);
  if (detach.empty()) return;
  detached_count_ += detach.size();
  const std::vector<std::uint32_t> to = context_.detach(detach);
  // The edges after the dropped ones have new ids.
  const auto renumber = [&](std::vector<search::Subtask>& subtasks) {
    for (auto& subtask : subtasks)
      if (subtask.entry.id < to.size()) subtask.entry.id = to[subtask.entry.id];
  };
  for (auto& plan : plan_.tasks) renumber(plan.subtasks);
  for (auto& flow : flows_)
    if (flow) renumber(flow->subtasks);
  for (auto& subtasks : scheduled_) renumber(subtasks);
}

void Session::finish() {
  committed_ = order_.size();
  checkpoints_.erase(checkpoints_.begin(), checkpoints_.end() - 1);
}

void Session::check_new(const std::vector<scenario::Task>& tasks) const {
  std::vector<scenario::Problem> problems =
      scenario::check_tasks(context_.built().scenario, tasks, &context_.built().spaces);
  std::erase_if(problems, [](const scenario::Problem& p) { return p.severity != scenario::Severity::error; });
  std::set<std::string> names;
  for (const auto& t : plan_.queried) names.insert(t.name);
  for (std::size_t i = 0; i < tasks.size(); ++i)
    if (names.count(tasks[i].name))
      problems.push_back({scenario::Severity::error, "tasks[" + std::to_string(i) + "].name",
                          "expected a name no task of the session has, found '" + tasks[i].name + "'"});
  if (!problems.empty()) throw scenario::InvalidScenario(std::move(problems));
}

const PlanResult& Session::add(std::vector<scenario::Task> tasks, double now, const core::StopCondition& stop) {
  check_clock(now);
  check_new(tasks);
  const auto t0 = std::chrono::steady_clock::now();
  commit(now);
  for (auto& t : tasks) {
    order_.push_back(static_cast<int>(plan_.queried.size()));
    plan_.tasks.push_back(not_begun(static_cast<int>(plan_.queried.size()), t.name, clock_));
    plan_.queried.push_back(std::move(t));
  }
  flows_.resize(plan_.queried.size());
  scheduled_.resize(plan_.queried.size());
  done_.resize(plan_.queried.size());
  carrier_.resize(plan_.queried.size(), -1);
  planned_at_.resize(plan_.queried.size(), clock_);
  context_.resize_tasks(plan_.queried.size());
  const PlanStats before = plan_.stats;
  const int replanned = replan(stop);
  record("tasks", static_cast<int>(tasks.size()), replanned, t0, before);
  return plan_;
}

void Session::record(const char* cause, int added, int replanned, std::chrono::steady_clock::time_point t0,
                     const PlanStats& before) {
  const PlanStats& after = plan_.stats;
  replannings_.push_back({.now = clock_,
                          .added = added,
                          .replanned = replanned,
                          .seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                          .search_s = after.search_s - before.search_s,
                          .auction_s = after.auction_s - before.auction_s,
                          .schedule_s = after.schedule_s - before.schedule_s,
                          .schedule_expansions = after.schedule.expansions - before.schedule.expansions,
                          .reorders = after.schedule.reorders - before.schedule.reorders,
                          .execution_s = executed_.execution_s,
                          .graph_reused = executed_.graph_reused,
                          .cause = cause});
  executed_ = {};
}

int Session::replan(const core::StopCondition& stop) {
  // The tasks scheduled before all but the last kReplanWindow of those
  // still to begin stay as they are: a backlog is not planned again in
  // full at each arrival (regret's rebids grow with its square).
  const std::size_t scheduled = checkpoints_.size() - 1;
  const std::size_t keep = scheduled > kReplanWindow ? scheduled - kReplanWindow : 0;
  // The schedule so far, every robot standing at least until the clock:
  // nothing planned now moves anyone earlier.
  schedule::Scheduler::Snapshot base = checkpoints_[keep];
  for (auto& trajectory : base.trajectories)
    if (trajectory.end_time() < clock_) trajectory.append(clock_, trajectory.end_pose());
  context_.scheduler().restore(std::move(base));

  const std::size_t first = committed_ + keep;
  CoordinatedRun run{.tasks = &plan_.queried};
  run.ids.assign(order_.begin() + static_cast<std::ptrdiff_t>(first), order_.end());
  for (const int id : run.ids) run.flows.push_back(flows_[id]);
  run.improvement_iterations = run.ids.size() >= 2 ? improvement_iterations_ : 0;
  run.unavailable = unavailable_;
  run.reserved.assign(unavailable_.size(), 0);
  for (std::size_t k = committed_; k < order_.size(); ++k)
    if (carrier_[order_[k]] >= 0) run.reserved[carrier_[order_[k]]] = 1;
  for (const auto& c : closures_)
    if (c.until > clock_) run.closed.push_back(c.placement);
  const std::vector<int> ids = run.ids;
  // A robot holding a payload that goes on gives way to no one meanwhile:
  // it would carry the payload off its way.
  for (std::size_t r = 0; r < run.reserved.size(); ++r)
    if (run.reserved[r]) context_.scheduler().set_immovable(static_cast<int>(r), true);
  const std::vector<char> reserved = run.reserved;
  // No improvement loop by default: each arrival plans the tasks not begun
  // again anyway, and on the fleets the loop's candidates cost up to five
  // times the replanning for under 2% of service time (docs/performance.md, Online).
  CoordinatedOutcome outcome = context_.coordinate(std::move(run), stats_, stop);
  for (std::size_t r = 0; r < reserved.size(); ++r)
    if (reserved[r]) context_.scheduler().set_immovable(static_cast<int>(r), unavailable_[r] != 0);
  reorders_ += outcome.reorders;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    planned_at_[ids[i]] = clock_;
    if (outcome.flows[i]) flows_[ids[i]] = outcome.flows[i];
    scheduled_[ids[i]] = std::move(outcome.given[i]);  // to schedule again (advance)
    plan_.tasks[ids[i]] = std::move(outcome.plans[i]);
    merge_done(plan_.tasks[ids[i]]);
  }
  std::string unavailable;
  for (std::size_t r = 0; r < unavailable_.size(); ++r)
    if (unavailable_[r]) unavailable += (unavailable.empty() ? "" : ", ") + context_.robot_names()[r];
  for (const int id : ids)
    if (plan_.tasks[id].status != Status::solved && !unavailable.empty())
      plan_.tasks[id].message +=
          " (given no task, being down for good or held up for good by one that is: " + unavailable + ")";
  for (std::size_t k = 0; k < ids.size(); ++k) order_[first + k] = ids[outcome.order[k]];
  checkpoints_.resize(keep);
  for (auto& c : outcome.checkpoints) checkpoints_.push_back(std::move(c));
  // A stop leaves the tasks not reached unplanned: no legs of theirs.
  while (checkpoints_.size() < keep + ids.size() + 1) checkpoints_.push_back(checkpoints_.back());
  for (const int id : ids)
    if (carrier_[id] >= 0 && plan_.tasks[id].status != Status::solved) stay_with_carrier(id);
  rebuild_plan();
  return static_cast<int>(ids.size());
}

void Session::stay_with_carrier(int task) {
  // Undelivered, it keeps no events (as in an executed history, section 11).
  const auto mine = [task](const schedule::ScheduleEvent& e) { return e.task == task; };
  past_.retime([&](const schedule::ScheduleEvent& e) { return mine(e) ? -1.0 : e.time; });
  for (auto& checkpoint : checkpoints_) std::erase_if(checkpoint.events, mine);
  context_.scheduler().restore(checkpoints_.back());
  const int h = carrier_[task];
  carrier_[task] = -1;
  done_[task].clear();
  unavailable_[h] = 1;
  context_.scheduler().set_immovable(h, true);
  plan_.tasks[task].subtasks.clear();
  plan_.tasks[task].message += "; it waits there on robot " + context_.robot_names()[h] + ", which stands for good";
}

void Session::rebuild_plan() {
  ++revision_;
  plan_.status = overall_status(plan_.tasks);
  plan_.stats = stats_;
  context_.write_figures(plan_, reorders_);
  plan_.schedule = without_second_pickups(past_.before(std::move(plan_.schedule)));
}

PlanResult Session::history() const {
  PlanResult h = plan_;
  for (TaskPlan& p : h.tasks)
    if (!committed(p.task)) p = not_begun(p.task, plan_.queried[p.task].name, clock_);
  h.status = overall_status(h.tasks);
  h.schedule = without_second_pickups(past_.before(schedule::Scheduler::schedule_of(checkpoints_.front())));
  h.stats.makespan_bound = context_.bound_for(h);
  return h;
}

}  // namespace itplan::planner
