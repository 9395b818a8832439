// What the online session is told while the fleet works (Session.hpp):
// robots late, down and up again, docks closed. Each is executed on the
// committed schedule by its execution graph, and what has not begun is
// planned again around the outcome.
#include <itplan/planner/Session.hpp>

#include "StopsForGood.hpp"

#include <itplan/Error.hpp>
#include <itplan/core/Numbers.hpp>
#include <itplan/execution/ExecutionGraph.hpp>
#include <itplan/execution/Executor.hpp>
#include <itplan/geometry/Motion.hpp>
#include <itplan/search/PathSmoothing.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace itplan::planner {
namespace {

using core::kInf;
// Metres within which two points of a way count as the same spot, for a report.
constexpr double kSameSpot = 0.05;

using EventKey = std::tuple<int, int, int, int, double>;
EventKey key_of(const schedule::ScheduleEvent& e) { return {e.task, static_cast<int>(e.kind), e.robot, e.to, e.time}; }

// The planned time at which the trajectory comes nearest `pose`, from
// `from` to `t` (the latest of those as near, for a way driven twice);
// none when it never comes within `tolerance`.
std::optional<double> planned_time_at(const schedule::Trajectory& trajectory, const geometry::Pose2& pose, double t,
                                      double from, double tolerance) {
  const auto& p = trajectory.points();
  std::vector<std::pair<double, double>> near;  // (distance, planned time)
  const auto consider = [&](double tau, const geometry::Pose2& q) {
    const double d = std::hypot(q.x - pose.x, q.y - pose.y);
    if (d <= tolerance) near.emplace_back(d, tau);
  };
  if (p.back().t <= t) consider(t, p.back().pose);  // standing at its end from then on
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double t0 = p[i].t, t1 = p[i + 1].t;
    if (t1 < from || t0 > t) continue;
    const double dx = p[i + 1].pose.x - p[i].pose.x, dy = p[i + 1].pose.y - p[i].pose.y;
    const double length2 = dx * dx + dy * dy;
    if (length2 == 0.0) {  // standing: planned there until t1
      consider(std::min(t, t1), p[i].pose);
      continue;
    }
    // The nearest point of the piece driven from `from` to `t`: a robot
    // reported a little ahead of its plan (clocks differ by milliseconds) is
    // where its plan has it at `t`, give or take.
    const double u = std::clamp(((pose.x - p[i].pose.x) * dx + (pose.y - p[i].pose.y) * dy) / length2, 0.0, 1.0);
    const double tau = std::clamp(t0 + u * (t1 - t0), std::max(t0, from), std::min(t1, t));
    consider(tau, trajectory.at(tau));
  }
  if (near.empty()) return std::nullopt;
  const double nearest = std::min_element(near.begin(), near.end())->first;
  std::optional<double> best;
  for (const auto& [d, tau] : near)
    if (d <= nearest + kSameSpot && (!best || tau > *best)) best = tau;
  return best;
}

}  // namespace

void Session::check_robot(int robot, const char* what) const {
  if (robot < 0 || robot >= static_cast<int>(down_until_.size()))
    throw UsageError(std::string("Session::") + what + ": expected a robot from 0 to " +
                     std::to_string(down_until_.size()) + " (exclusive), found " + std::to_string(robot));
}

std::vector<int> Session::robot_types() const {
  const scenario::Scenario& s = context_.built().scenario;
  std::vector<int> types;
  for (const auto& robot : s.robots) types.push_back(s.agent_type_index(robot.type));
  return types;
}

std::vector<schedule::Mover> Session::movers() const {
  return schedule::movers_of(context_.built().scenario.agent_types, robot_types());
}

schedule::Schedule Session::committed_schedule() const {
  return past_.before(schedule::Scheduler::schedule_of(checkpoints_.front()));
}

void Session::strand(int task, int robot, double since) {
  TaskPlan& plan = plan_.tasks[task];
  plan.status = Status::stranded;
  plan.stranded = TaskPlan::Stranded{robot, since};
  plan.message = "task '" + plan_.queried[task].name + "': stranded on robot " + context_.robot_names()[robot] +
                 ", down for good since t = " + core::number_text(since) + " s";
}

double Session::live_from() const {
  double from = 0.0;
  for (const auto& trajectory : checkpoints_.front().trajectories) from = std::max(from, trajectory.points().front().t);
  return from;
}

void Session::apply(execution::Faults faults, double from) {
  schedule::Scheduler::Snapshot live = checkpoints_.front();
  // The live part alone, from where every robot's live trajectory has
  // begun: what the session archived before it has happened, is done before
  // `from`, and cannot wait for the fault (a day's history made each
  // fault's graph grow with the day).
  const schedule::Schedule full =
      past_.events_from(schedule::Scheduler::schedule_of(checkpoints_.front()), live_from());
  const auto t0 = std::chrono::steady_clock::now();
  const execution::ExecutionGraph graph =
      execution::execution_graph(full, movers(), context_.scheduler().time_step(), &graph_cache_);
  // Closures told before are kept too: they move nothing that already waits for them.
  faults.closures = closures_;
  const execution::Execution run = execution::execute(full, graph, faults, 0, execution::Policy::reorder);
  executed_.execution_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  executed_.graph_reused = graph_cache_.reused();

  // Before `from` nothing was faulted, so the outcome is the schedule as it was.
  for (std::size_t r = 0; r < live.trajectories.size(); ++r) {
    // A robot that began every step at its planned time, and ended every
    // motion and hand-off then, keeps its trajectory as it was, point for
    // point: the next fault's graph then finds it as it last saw it (a
    // step standing ends when the next begins).
    const auto& planned = graph.robots[r];
    const auto& actual = run.steps[r];
    const bool kept =
        std::equal(planned.begin(), planned.end(), actual.begin(), actual.end(),
                   [](const execution::Step& p, const execution::StepTimes& a) {
                     return p.start == a.start && (p.kind == execution::StepKind::stand || p.end == a.end);
                   });
    if (kept) continue;
    std::vector<schedule::TimedPose> points = live.trajectories[r].until(from).points();
    for (const auto& q : run.executed.robots[r].points())
      if (q.t > from) points.push_back(q);
    live.trajectories[r] = schedule::Trajectory::of_points(std::move(points));
  }

  // Events: when they now happen; those of payloads left undelivered go
  // (as in an executed history, section 11).
  std::vector<char> undelivered(plan_.queried.size(), 0);
  for (const auto& u : run.undelivered) undelivered[u.task] = 1;
  std::map<EventKey, double> moved;
  for (std::size_t i = 0; i < full.events.size(); ++i) moved[key_of(full.events[i])] = run.event_times[i];
  const auto time_of = [&](const schedule::ScheduleEvent& e) {
    if (undelivered[e.task]) return -1.0;
    const auto it = moved.find(key_of(e));
    return it == moved.end() ? e.time : it->second;
  };
  past_.retime(time_of);
  for (auto& e : live.events) e.time = time_of(e);
  std::erase_if(live.events, [](const schedule::ScheduleEvent& e) { return e.time < 0.0; });
  std::stable_sort(live.events.begin(), live.events.end(),
                   [](const schedule::ScheduleEvent& a, const schedule::ScheduleEvent& b) { return a.time < b.time; });

  for (const auto& u : run.undelivered) {
    TaskPlan& plan = plan_.tasks[u.task];
    const std::string& name = plan_.queried[u.task].name;
    if (u.stranded) {
      strand(u.task, u.robot, u.since);
    } else {
      plan.status = Status::unscheduled;
      plan.subtasks.clear();  // as a task no schedule was found for
      plan.message = "task '" + name + "': its robots cannot go on" +
                     (u.waits_on >= 0 ? ", held up by robot " + context_.robot_names()[u.waits_on] + ", down for good"
                                      : std::string());
    }
  }
  // A robot with a step it never ends stands where it stopped for good.
  for (std::size_t r = 0; r < run.steps.size(); ++r) {
    const bool stuck = std::any_of(run.steps[r].begin(), run.steps[r].end(),
                                   [](const execution::StepTimes& st) { return st.end < 0.0; });
    if (stuck) unavailable_[r] = 1;
  }
  for (const auto& b : faults.breakdowns)
    if (!b.duration) unavailable_[b.robot] = 1;
  for (std::size_t r = 0; r < unavailable_.size(); ++r)
    context_.scheduler().set_immovable(static_cast<int>(r), unavailable_[r] != 0);
  context_.scheduler().restore(live);
  checkpoints_ = {std::move(live)};
}

void Session::stand_for_good(int robot, double t) {
  const std::vector<int> types = robot_types();
  schedule::Scheduler::Snapshot live = checkpoints_.front();
  const schedule::Schedule full = committed_schedule();
  std::vector<double> broken(live.trajectories.size(), kInf);
  broken[robot] = t;
  // Roadmap vertices by layer and pose: where a robot that stands may work on from.
  const graph::Roadmap& roadmap = context_.built().combined.roadmap;
  // Made when first asked (4 ms at 250 robots): most breakdowns hold no one else up.
  std::map<std::tuple<int, double, double, double>, graph::VertexId> vertices;
  bool made = false;
  const auto vertex_of = [&](int r, const geometry::Pose2& p) {
    for (graph::VertexId v = 0; !made && v < roadmap.num_vertices(); ++v) {
      const graph::VertexData& d = roadmap.vertex(v);
      if (d.layer >= 0 && !roadmap.detached(v))
        vertices.emplace(std::make_tuple(d.layer, d.pose.x, d.pose.y, d.pose.theta), v);
    }
    made = true;
    const auto it = vertices.find({types[r], p.x, p.y, p.theta});
    return it == vertices.end() ? graph::kNone : it->second;
  };
  const auto stands_from = [&] {
    std::vector<double> stops = detail::stops_for_good(full, movers(), context_.scheduler().time_step(), broken);
    // A hand-off under way stands its robots at the dock: the same poses from now on.
    for (double& stop : stops) stop = std::isfinite(stop) ? std::max(stop, t) : stop;
    return stops;
  };
  std::vector<double> stops = stands_from();
  // A robot held up between roadmap poses stands at the last it passed (from
  // the clock on) instead, so that it can work on or its payload go on from
  // there; standing earlier, it may be in others' way: again to a fixed point.
  for (bool snapped = true; snapped;) {
    snapped = false;
    for (std::size_t r = 0; r < stops.size(); ++r) {
      if (!std::isfinite(stops[r]) || static_cast<int>(r) == robot) continue;
      const int rr = static_cast<int>(r);
      if (vertex_of(rr, full.robots[r].at(stops[r])) != graph::kNone) continue;
      const auto& points = full.robots[r].points();
      for (auto q = points.rbegin(); q != points.rend(); ++q) {
        if (q->t >= stops[r]) continue;
        if (q->t < t) break;
        if (vertex_of(rr, q->pose) == graph::kNone) continue;
        broken[r] = q->t;
        snapped = true;
        break;
      }
    }
    if (snapped) {
      for (std::size_t r = 0; r < stops.size(); ++r) broken[r] = std::min(broken[r], stops[r]);
      stops = stands_from();
    }
  }
  for (std::size_t r = 0; r < stops.size(); ++r)
    if (std::isfinite(stops[r])) live.trajectories[r] = live.trajectories[r].until(stops[r]);
  // Each committed payload's events up to the first that no longer happens.
  const std::size_t tasks = plan_.queried.size();
  std::vector<int> holder(tasks, -1), handoffs(tasks, 0);
  std::vector<char> cut(tasks, 0), had(tasks, 0), delivered(tasks, 0);
  std::set<EventKey> happened;
  for (const auto& e : full.events) {
    had[e.task] = 1;
    if (cut[e.task] || !detail::happens(e, stops)) {
      cut[e.task] = 1;
      continue;
    }
    happened.insert(key_of(e));
    holder[e.task] = e.kind == schedule::EventKind::handoff ? e.to : e.robot;
    handoffs[e.task] += e.kind == schedule::EventKind::handoff;
    delivered[e.task] = e.kind == schedule::EventKind::dropoff;
  }
  // A robot held where it stands at a roadmap pose, the vertex; kNone else.
  const auto vertex_at = [&](std::size_t r) { return vertex_of(static_cast<int>(r), live.trajectories[r].end_pose()); };
  // A payload on a robot that stands where its part ends (at the dock, its
  // next carrier down or held up) goes on from there: planned again, that
  // robot carrying it first.
  std::vector<graph::VertexId> from(tasks, graph::kNone);
  for (std::size_t task = 0; task < tasks; ++task) {
    const int h = holder[task];
    if (!had[task] || !cut[task] || delivered[task] || h < 0 || h == robot || context_.method() != Method::it) continue;
    if (down_until_[h] && std::isinf(*down_until_[h])) continue;
    const auto& subtasks = plan_.tasks[task].subtasks;
    const auto m = static_cast<std::size_t>(handoffs[task]);
    if (m >= subtasks.size() || subtasks[m].robot != h || subtasks[m].vertices.empty()) continue;
    const graph::VertexId there = vertex_at(static_cast<std::size_t>(h));
    const auto& way = subtasks[m].vertices;
    if (there == graph::kNone || std::find(way.begin(), way.end(), there) == way.end()) continue;
    from[task] = there;
  }
  // A payload not delivered keeps no events (as in an executed history,
  // section 11), but one that goes on keeps those that happened.
  const auto gone = [&](const schedule::ScheduleEvent& e) {
    return cut[e.task] && !delivered[e.task] && (from[e.task] == graph::kNone || !happened.count(key_of(e)));
  };
  past_.retime([&](const schedule::ScheduleEvent& e) { return gone(e) ? -1.0 : e.time; });
  std::erase_if(live.events, gone);
  std::vector<int> again;  // committed tasks whose payload no robot took yet, or goes on: planned again
  for (std::size_t task = 0; task < tasks; ++task) {
    if (!had[task] || !cut[task] || delivered[task]) continue;
    TaskPlan& plan = plan_.tasks[task];
    const std::string& name = plan_.queried[task].name;
    const int h = holder[task];
    if (h < 0) {
      again.push_back(static_cast<int>(task));
    } else if (from[task] != graph::kNone) {
      auto& done = done_[task];
      done.assign(plan.subtasks.begin(), plan.subtasks.begin() + handoffs[task] + 1);
      done.back().handoff.reset();
      cut_at(done.back(), from[task]);
      carrier_[task] = h;
      context_.continue_from(static_cast<int>(task), h, from[task]);
      again.push_back(static_cast<int>(task));
    } else if (h == robot || (down_until_[h] && std::isinf(*down_until_[h]))) {
      strand(static_cast<int>(task), h, h == robot ? t : down_since_[h]);
    } else {
      plan.status = Status::unscheduled;
      plan.subtasks.clear();
      plan.message = "task '" + name + "': its payload waits on robot " + context_.robot_names()[h] +
                     ", held where it stands for good since t = " + core::number_text(stops[h]) + " s: robot " +
                     context_.robot_names()[robot] + ", down for good, is in its way or was to take it";
    }
  }
  // A robot held where it stands that holds no payload, or one that goes
  // on, and stands at a roadmap pose works on from there (its way was
  // blocked, not it); else it stands for good too.
  std::vector<char> holds(stops.size(), 0);
  for (std::size_t task = 0; task < tasks; ++task)
    if (cut[task] && !delivered[task] && holder[task] >= 0 && from[task] == graph::kNone) holds[holder[task]] = 1;
  for (std::size_t r = 0; r < stops.size(); ++r) {
    if (!std::isfinite(stops[r])) continue;
    const graph::VertexId there = holds[r] || static_cast<int>(r) == robot ? graph::kNone : vertex_at(r);
    if (there != graph::kNone)
      live.parked[r] = there;
    else
      unavailable_[r] = 1;
  }
  // What the cut payloads were carried through is no one's any more.
  std::erase_if(live.carried, [&](const auto& c) { return cut[c.first] && !delivered[c.first]; });
  for (const int task : again) {
    // Out of the committed ones, first among those to plan.
    const auto end = order_.begin() + static_cast<std::ptrdiff_t>(committed_);
    if (const auto at = std::find(order_.begin(), end, task); at != end) {
      order_.erase(at);
      order_.insert(order_.begin() + static_cast<std::ptrdiff_t>(--committed_), task);
    }
    if (carrier_[task] >= 0) {
      // Planned from where its payload stands (continue_from above).
    } else if (context_.carrier_of(task) >= 0) {
      // Its payload went on once and is not picked up now: from its start afresh.
      context_.start_afresh(task);
      done_[task].clear();
    } else {
      // Its nodes again, those it was planned with.
      const search::TaskNodes nodes = context_.built().task_nodes[static_cast<std::size_t>(task)];
      std::erase_if(retired_nodes_, [&](graph::VertexId v) { return v >= nodes.start && v < nodes.end; });
      context_.renew_detached_nodes(task);
    }
    plan_.tasks[task].status = Status::pending;
    plan_.tasks[task].subtasks.clear();
    plan_.tasks[task].message = "task '" + plan_.queried[task].name + "': planned again";
    planned_at_[task] = clock_;
  }
  unavailable_[robot] = 1;
  for (std::size_t r = 0; r < unavailable_.size(); ++r)
    context_.scheduler().set_immovable(static_cast<int>(r), unavailable_[r] != 0);
  context_.scheduler().restore(live);
  checkpoints_ = {std::move(live)};
}

void Session::cut_at(search::Subtask& part, graph::VertexId at) const {
  auto& way = part.vertices;
  const auto last = std::find(way.rbegin(), way.rend(), at);
  if (last == way.rbegin()) return;  // it stands where its part ends: as it was
  way.erase(last.base(), way.end());
  const BuiltRoadmap& b = context_.built();
  const geometry::AgentType& type = b.scenario.agent_types[part.type];
  part.duration = 0.0;
  for (std::size_t i = 1; i < way.size(); ++i)
    part.duration += geometry::motion_duration(type, b.combined.roadmap.vertex(way[i - 1]).pose,
                                               b.combined.roadmap.vertex(way[i]).pose);
  part.planned_duration.reset();
  std::vector<search::Subtask> one{part};
  search::write_subtask_paths(b.combined.roadmap, one, b.spaces, b.scenario.planner.prm.resolution);
  part = std::move(one.front());
}

double Session::done_cost(int task) const {
  double cost = 0.0;
  for (const auto& s : done_[static_cast<std::size_t>(task)]) cost += s.duration + (s.handoff ? s.handoff->cost : 0.0);
  return cost;
}

void Session::unmerge_done(TaskPlan& plan) const {
  const double before = done_cost(plan.task);
  if (before == 0.0 || plan.subtasks.empty()) return;
  plan.cost -= before;
  plan.roadmap_cost -= before;
  if (plan.planned_cost) *plan.planned_cost -= before;
}

void Session::merge_done(TaskPlan& plan) const {
  const auto& done = done_[static_cast<std::size_t>(plan.task)];
  if (done.empty() || plan.subtasks.empty()) return;
  // The carrier's part so far and its part from where it stood are one part.
  std::vector<search::Subtask> merged(done.begin(), done.end());
  search::Subtask& joined = merged.back();
  const search::Subtask& first = plan.subtasks.front();
  const double before = done_cost(plan.task);  // what was carried so far
  if (first.planned_duration) joined.planned_duration = joined.duration + *first.planned_duration;
  joined.duration += first.duration;
  joined.vertices.insert(joined.vertices.end(), first.vertices.begin() + 1, first.vertices.end());
  joined.path.insert(joined.path.end(), first.path.begin() + 1, first.path.end());
  joined.handoff = first.handoff;
  joined.carrier = -1;
  merged.insert(merged.end(), plan.subtasks.begin() + 1, plan.subtasks.end());
  plan.subtasks = std::move(merged);
  plan.cost += before;
  plan.roadmap_cost += before;
  if (plan.planned_cost) *plan.planned_cost += before;
}

const PlanResult& Session::replan_after(const char* cause, std::chrono::steady_clock::time_point t0,
                                        const core::StopCondition& stop) {
  const PlanStats before = plan_.stats;
  const int replanned = replan(stop);
  record(cause, 0, replanned, t0, before);
  return plan_;
}

void Session::set_late_tolerance(double seconds) {
  if (std::isnan(seconds)) throw UsageError("Session::set_late_tolerance: expected a number of seconds, found NaN");
  late_tolerance_ = seconds;
}

double Session::late_tolerance() const { return std::max(late_tolerance_, context_.scheduler().time_step()); }

const PlanResult& Session::report(int robot, double t, const geometry::Pose2& pose, const core::StopCondition& stop) {
  check_robot(robot, "report");
  check_clock(t);
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta))
    throw UsageError("Session::report: expected a finite pose");
  const auto t0 = std::chrono::steady_clock::now();
  const scenario::Scenario& s = context_.built().scenario;
  const double radius = geometry::bounding_radius(s.agent_types[s.agent_type_index(s.robots[robot].type)].footprint);
  // Found before anything changes, so that a bad report changes nothing.
  const double from = live_from();
  const schedule::Trajectory& way = checkpoints_.back().trajectories[robot];
  const std::optional<double> tau = planned_time_at(way, pose, t, from, radius);
  if (!tau) {
    const geometry::Pose2 planned = way.at(t);
    throw UsageError("Session::report: robot " + context_.robot_names()[robot] + " at (" + core::number_text(pose.x) +
                     ", " + core::number_text(pose.y) + ") at t = " + core::number_text(t) +
                     " s is not on its planned way since t = " + core::number_text(from) + " s (planned at (" +
                     core::number_text(planned.x) + ", " + core::number_text(planned.y) + ") then; expected within " +
                     core::number_text(radius) + " m of it)");
  }
  const bool again = commit(t, *tau);  // what the lateness is executed from stays in the scheduler
  // On time, within the schedule's grid, or early (a step never begins
  // before its planned start): nothing to do but what advance() does.
  // Vehicles report many times a second; a report that changes nothing
  // is no replanning.
  if (t - *tau <= late_tolerance()) {
    if (again) return replan_after("report", t0, stop);
    return plan_;
  }
  execution::Faults faults;
  faults.breakdowns.push_back({robot, *tau, t - *tau});
  apply(std::move(faults), *tau);
  plan_.faults.push_back({robot, execution::FaultKind::delay, *tau, t, pose, -1});
  return replan_after("report", t0, stop);
}

const PlanResult& Session::robot_down(int robot, double t, std::optional<double> until,
                                      const core::StopCondition& stop) {
  check_robot(robot, "robot_down");
  check_clock(t);
  if (until && std::isinf(*until) && *until > 0) until.reset();
  if (until && !(*until > t))
    throw UsageError("Session::robot_down: expected `until` after t = " + core::number_text(t) + " s, found " +
                     core::number_text(*until));
  if (down_until_[robot] && *down_until_[robot] > t)
    throw UsageError("Session::robot_down: robot " + context_.robot_names()[robot] + " is down already");
  const auto t0 = std::chrono::steady_clock::now();
  commit(t);
  plan_.faults.push_back({robot, execution::FaultKind::breakdown, t, until.value_or(kInf),
                          checkpoints_.front().trajectories[robot].at(t), -1});
  if (until) {
    execution::Faults faults;
    faults.breakdowns.push_back({robot, t, *until - t});
    apply(std::move(faults), t);
  } else {
    stand_for_good(robot, t);
  }
  if (until) {
    // Standing idle, it is held there until then too.
    auto front = checkpoints_.front();
    auto& trajectory = front.trajectories[robot];
    if (trajectory.end_time() < *until) {
      trajectory.append(*until, trajectory.end_pose());
      context_.scheduler().restore(front);
      checkpoints_ = {std::move(front)};
    }
  }
  down_until_[robot] = until ? *until : kInf;
  down_since_[robot] = t;
  return replan_after("down", t0, stop);
}

const PlanResult& Session::robot_up(int robot, double t, const core::StopCondition& stop) {
  check_robot(robot, "robot_up");
  check_clock(t);
  const std::string& name = context_.robot_names()[robot];
  if (!down_until_[robot] || *down_until_[robot] <= t)
    throw UsageError("Session::robot_up: robot " + name + " is not down at t = " + core::number_text(t) + " s");
  const auto& front = checkpoints_.front();
  const schedule::Trajectory& trajectory = front.trajectories[robot];
  if (std::isinf(*down_until_[robot])) {
    const geometry::Pose2& parked = context_.built().combined.roadmap.vertex(front.parked[robot]).pose;
    const bool holds = std::any_of(plan_.tasks.begin(), plan_.tasks.end(), [&](const TaskPlan& p) {
      return p.status == Status::stranded && p.stranded && p.stranded->robot == robot;
    });
    if (!(trajectory.end_pose() == parked) || holds)
      throw UsageError("Session::robot_up: robot " + name + " broke down for good at t = " +
                       core::number_text(down_since_[robot]) + " s " + (holds ? "holding a payload" : "on its way") +
                       "; what it was doing is not resumed (a breakdown that ends is reported with its `until`)");
  }
  const auto t0 = std::chrono::steady_clock::now();
  commit(t);
  auto live = checkpoints_.front();
  auto& mine = live.trajectories[robot];
  // Held only standing idle: it is free from now (a motion it was on resumes at its `until`, as planned).
  const auto& p = mine.points();
  const bool idle_after =
      std::all_of(p.begin(), p.end(), [&](const schedule::TimedPose& q) { return q.t <= t || q.pose == mine.at(t); });
  if (idle_after && mine.end_time() > t) mine = mine.until(t);
  down_until_[robot].reset();
  for (auto f = plan_.faults.rbegin(); f != plan_.faults.rend(); ++f)
    if (f->robot == robot && f->kind == execution::FaultKind::breakdown) {
      f->end = std::min(f->end, t);  // up again from t
      break;
    }
  unavailable_[robot] = 0;
  context_.scheduler().set_immovable(robot, false);
  context_.scheduler().restore(live);
  checkpoints_ = {std::move(live)};
  return replan_after("up", t0, stop);
}

const PlanResult& Session::close(int placement, double from, double until, const core::StopCondition& stop) {
  const int placements = static_cast<int>(context_.built().scenario.placements.size());
  if (placement < 0 || placement >= placements)
    throw UsageError("Session::close: expected a placement from 0 to " + std::to_string(placements) +
                     " (exclusive), found " + std::to_string(placement));
  if (!std::isfinite(from) || !std::isfinite(until) || !(until > from) || !(until > clock_))
    throw UsageError(
        "Session::close: expected `until` after `from` and after the clock, t = " + core::number_text(clock_) +
        " s; found from " + core::number_text(from) + " until " + core::number_text(until));
  const auto t0 = std::chrono::steady_clock::now();
  commit(clock_);
  from = std::max(from, clock_);
  closures_.push_back({placement, from, until});
  plan_.faults.push_back({-1, execution::FaultKind::closure, from, until, {}, placement});
  // Flows kept to plan tasks again with may hand over there: searched afresh.
  for (std::size_t k = committed_; k < order_.size(); ++k) {
    auto& flow = flows_[order_[k]];
    if (!flow) continue;
    const bool there = std::any_of(flow->subtasks.begin(), flow->subtasks.end(), [&](const search::Subtask& sub) {
      return sub.handoff && sub.handoff->placement == placement;
    });
    if (there) flow.reset();
  }
  apply({}, from);
  return replan_after("close", t0, stop);
}

}  // namespace itplan::planner
