#include <itplan/execution/Executor.hpp>

#include "Timeline.hpp"

#include <itplan/Error.hpp>
#include <itplan/core/Numbers.hpp>
#include <itplan/core/Rng.hpp>

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>

namespace itplan::execution {
namespace {

using core::kInf;

// A point of a robot's clock: at real time t it has come to planned time sigma.
struct Knot {
  double t, sigma;
};

struct Window {
  double from, until;  // until infinite: for good
};

class Simulation {
 public:
  Simulation(const schedule::Schedule& schedule, const ExecutionGraph& graph, const Faults& faults, std::uint64_t seed)
      : schedule_(schedule), graph_(graph), faults_(faults), lines_(detail::timelines_of(schedule)) {
    const std::size_t n = graph.robots.size();
    if (n != schedule.robots.size()) throw UsageError("execute: the graph is of another schedule");
    prereqs_.resize(n);
    dependents_.resize(n);
    times_.resize(n);
    begun_.resize(n);
    for (std::size_t r = 0; r < n; ++r) {
      prereqs_[r].resize(graph.robots[r].size());
      dependents_[r].resize(graph.robots[r].size());
      times_[r].resize(graph.robots[r].size());
      begun_[r].assign(graph.robots[r].size(), 0);
    }
    for (const auto& d : graph.dependencies) {
      prereqs_[d.step.robot][d.step.step].push_back(d.after);
      dependents_[d.after.robot][d.after.step].push_back(d.step);
    }
    robots_.resize(n);
    windows_.resize(n);
    for (const auto& b : faults.breakdowns) {
      if (b.robot < 0 || b.robot >= static_cast<int>(n)) throw UsageError("execute: a breakdown of no robot");
      windows_[b.robot].push_back({b.time, b.duration ? b.time + *b.duration : kInf});
    }
    for (auto& w : windows_)
      std::sort(w.begin(), w.end(), [](const Window& a, const Window& b) { return a.from < b.from; });
    for (std::size_t r = 0; r < n; ++r) {
      auto& robot = robots_[r];
      robot.rng = core::Rng(core::derive_seed(seed, core::SeedStream::execution_delays, r));
      robot.next_stop = draw_gap(robot);
      knot(robot, {0.0, 0.0});
    }
  }

  Execution run(const core::StopCondition& stop) {
    for (std::size_t r = 0; r < robots_.size(); ++r) try_begin(static_cast<int>(r));
    for (long events = 0; !queue_.empty(); ++events) {
      if (events % 1024 == 0 && stop.expired()) {
        summary_.cut_short = true;
        break;
      }
      const auto [t, r, s] = queue_.top();
      queue_.pop();
      finish(r, s, t);
    }
    return result();
  }

 private:
  struct RobotState {
    core::Rng rng{0};
    std::size_t next = 0;  // the step it begins next
    double ready = 0.0;    // when it finished the step before
    double driven = 0.0;   // seconds of driving so far
    double next_stop = kInf;
    std::vector<Knot> knots;
  };

  // The clock's next point; an offset added and taken away may come out an ulp early, never earlier than the last.
  static void knot(RobotState& robot, Knot k) {
    if (!robot.knots.empty()) k.t = std::max(k.t, robot.knots.back().t);
    robot.knots.push_back(k);
  }

  double draw_gap(RobotState& robot) {
    if (!faults_.delays || !(faults_.delays->rate > 0.0)) return kInf;
    return robot.driven - std::log(1.0 - robot.rng.uniform01()) / faults_.delays->rate;
  }

  // The first time from t on at which the robot is not down; infinite if it is down for good by then.
  double up_from(int r, double t) const {
    for (const auto& w : windows_[r])
      if (w.from <= t && t < w.until) t = w.until;
    return t;
  }
  // The first breakdown to begin after t.
  double next_breakdown(int r, double t) const {
    for (const auto& w : windows_[r])
      if (w.from > t) return w.from;
    return kInf;
  }
  double open_from(int placement, double t) const {
    for (bool moved = true; moved;) {
      moved = false;
      for (const auto& c : faults_.closures)
        if (c.placement == placement && c.from <= t && t < c.until) t = c.until, moved = true;
    }
    return t;
  }

  bool may_begin(int r, std::size_t s) const {
    if (robots_[r].next != s || begun_[r][s]) return false;
    for (const auto& p : prereqs_[r][s])
      if (times_[p.robot][p.step].end < 0.0) return false;
    return true;
  }

  // When the robot could begin step s, by its own clock and what it waits for.
  double earliest(int r, std::size_t s, double& waited_for_others) const {
    const Step& step = graph_.robots[r][s];
    const double own = std::max(robots_[r].ready, step.start);
    double others = own;
    for (const auto& p : prereqs_[r][s]) others = std::max(others, times_[p.robot][p.step].end);
    waited_for_others = others - own;
    return others;
  }

  void try_begin(int r) {
    const std::size_t s = robots_[r].next;
    if (s >= graph_.robots[r].size() || !may_begin(r, s)) return;
    const Step& step = graph_.robots[r][s];
    double waited = 0.0;
    double start = earliest(r, s, waited);
    // A hand-off begins for both its robots at once.
    int partner = -1;
    std::size_t ps = 0;
    if (step.kind == StepKind::handoff) {
      const auto& e = schedule_.events[step.event];
      if (step.start == e.time) {
        partner = e.robot == r ? e.to : e.robot;
        const int found = graph_.step_starting_at(partner, e.time);
        if (found < 0 || !may_begin(partner, static_cast<std::size_t>(found))) return;
        ps = static_cast<std::size_t>(found);
        double partner_waited = 0.0;
        start = std::max(start, earliest(partner, ps, partner_waited));
      }
    }
    for (double before = -1.0; before != start;) {
      before = start;
      start = up_from(r, start);
      if (partner >= 0) {
        start = up_from(partner, start);
        start = open_from(schedule_.events[step.event].placement, start);
      }
    }
    if (!std::isfinite(start)) return;  // one of them is down for good: neither goes on
    begin(r, s, start, waited);
    if (partner >= 0) {
      double partner_waited = 0.0;
      earliest(partner, ps, partner_waited);
      begin(partner, ps, start, partner_waited);
    }
  }

  void begin(int r, std::size_t s, double start, double waited) {
    auto& robot = robots_[r];
    const Step& step = graph_.robots[r][s];
    begun_[r][s] = 1;
    times_[r][s].start = start;
    summary_.waiting_s += waited;
    knot(robot, {start, step.start});
    double end = start;
    if (step.kind != StepKind::stand) end = progress(r, step, start, step.kind == StepKind::move);
    if (!std::isfinite(end)) return;  // down for good on the way
    knot(robot, {end, step.end});
    queue_.push({end, r, s});
  }

  // Moves (or stands, for a hand-off) through the step from `start` at the
  // planned rate, held by delays while driving and by breakdowns; the real
  // time it ends, infinite if it breaks down for good on the way.
  double progress(int r, const Step& step, double start, bool driving) {
    auto& robot = robots_[r];
    double sigma = step.start, offset = start - step.start;
    while (sigma < step.end) {
      const double t = sigma + offset;
      const double up = up_from(r, t);
      if (up > t) {
        knot(robot, {t, sigma});
        if (!std::isfinite(up)) return kInf;
        offset += up - t;
        knot(robot, {up, sigma});
        continue;
      }
      const double to_stop = driving ? robot.next_stop - robot.driven : kInf;
      const double to_breakdown = next_breakdown(r, t) - t;
      const double rest = step.end - sigma;
      if (rest <= to_stop && rest <= to_breakdown) {
        if (driving) robot.driven += rest;
        sigma = step.end;
        break;
      }
      const double run = std::min(to_stop, to_breakdown);
      sigma += run;
      if (driving) robot.driven += run;
      if (to_stop <= to_breakdown) {
        const double at = sigma + offset;
        const double hold = robot.rng.uniform(faults_.delays->min, faults_.delays->max);
        knot(robot, {at, sigma});
        offset += hold;
        knot(robot, {at + hold, sigma});
        faults_out_.push_back({r, FaultKind::delay, at, at + hold, lines_[r].trajectory.at(sigma), -1});
        ++summary_.delays;
        summary_.delayed_s += hold;
        robot.driven = robot.next_stop;
        robot.next_stop = draw_gap(robot);
      }
    }
    return std::max(step.end + offset, robot.knots.back().t);
  }

  void finish(int r, std::size_t s, double t) {
    times_[r][s].end = t;
    robots_[r].next = s + 1;
    robots_[r].ready = t;
    try_begin(r);
    for (const auto& d : dependents_[r][s]) try_begin(d.robot);
  }

  // The pose at planned time sigma, exactly a trajectory point's where it is one.
  static geometry::Pose2 pose_at(const schedule::Trajectory& trajectory, double sigma) {
    const auto& pts = trajectory.points();
    const auto it =
        std::lower_bound(pts.begin(), pts.end(), sigma, [](const schedule::TimedPose& p, double v) { return p.t < v; });
    if (it != pts.end() && it->t == sigma) return it->pose;
    return trajectory.at(sigma);
  }

  schedule::Trajectory executed_trajectory(int r) const {
    const auto& plan = lines_[r].trajectory;
    std::vector<Knot> knots;
    for (const auto& k : robots_[r].knots)
      if (knots.empty() || k.t != knots.back().t || k.sigma != knots.back().sigma) knots.push_back(k);
    // Knots on a straight stretch of the clock (no hold, no jump) say nothing.
    auto offset = [](const Knot& k) { return k.t - k.sigma; };
    std::vector<Knot> bends;
    for (std::size_t i = 0; i < knots.size(); ++i) {
      if (i > 0 && i + 1 < knots.size() && offset(knots[i - 1]) == offset(knots[i]) &&
          offset(knots[i]) == offset(knots[i + 1]) && knots[i - 1].sigma < knots[i].sigma &&
          knots[i].sigma < knots[i + 1].sigma)
        continue;
      bends.push_back(knots[i]);
    }
    schedule::Trajectory out(0.0, plan.points().front().pose);
    const auto& pts = plan.points();
    for (std::size_t i = 1; i < bends.size(); ++i) {
      const Knot& a = bends[i - 1];
      const Knot& b = bends[i];
      if (b.sigma > a.sigma && b.t > a.t) {
        auto it = std::upper_bound(pts.begin(), pts.end(), a.sigma,
                                   [](double v, const schedule::TimedPose& p) { return v < p.t; });
        for (; it != pts.end() && it->t < b.sigma; ++it) out.append(std::min(b.t, it->t + offset(a)), it->pose);
      }
      out.append(b.t, pose_at(plan, b.sigma));
    }
    return out;
  }

  // When the robot came to planned time t: the start of its step there, else the end of the one ending there.
  double actual_time(int r, double t) const {
    if (r < 0) return -1.0;
    const auto& steps = graph_.robots[r];
    for (std::size_t s = 0; s < steps.size(); ++s) {
      if (steps[s].start == t) return times_[r][s].start;
      if (steps[s].end == t && (s + 1 == steps.size() || steps[s + 1].start != t)) return times_[r][s].end;
    }
    return steps.empty() && t == 0.0 ? 0.0 : -1.0;
  }

  bool down_for_good(int r) const {
    for (const auto& w : windows_[r])
      if (!std::isfinite(w.until)) return true;
    return false;
  }

  // Whom robot r waits on, followed to a robot down for good (its index), or -1 for a cycle.
  int waits_on(int r) const {
    std::vector<char> seen(robots_.size(), 0);
    while (r >= 0 && !seen[r]) {
      seen[r] = 1;
      if (down_for_good(r) && robots_[r].next < graph_.robots[r].size()) return r;
      const std::size_t s = robots_[r].next;
      if (s >= graph_.robots[r].size()) return -1;
      int next = -1;
      for (const auto& p : prereqs_[r][s])
        if (times_[p.robot][p.step].end < 0.0) next = p.robot;
      const Step& step = graph_.robots[r][s];
      if (next < 0 && step.kind == StepKind::handoff) {
        const auto& e = schedule_.events[step.event];
        next = e.robot == r ? e.to : e.robot;
      }
      r = next;
    }
    return -1;
  }

  Execution result() {
    Execution out;
    out.steps = times_;
    const std::size_t n = robots_.size();
    for (std::size_t r = 0; r < n; ++r) out.executed.robots.push_back(executed_trajectory(static_cast<int>(r)));
    // Events that happened, by task: a payload's events are kept only when it was delivered.
    const std::size_t tasks = task_count();
    std::vector<std::vector<schedule::ScheduleEvent>> by_task(tasks);
    std::vector<char> delivered(tasks, 0);
    std::vector<int> holder(tasks, -1);
    for (const auto& e : schedule_.events) {
      const double t = actual_time(e.robot, e.time);
      if (t < 0.0) continue;
      schedule::ScheduleEvent happened = e;
      happened.time = t;
      by_task[e.task].push_back(happened);
      holder[e.task] = e.kind == schedule::EventKind::handoff ? e.to : e.robot;
      if (e.kind == schedule::EventKind::dropoff) delivered[e.task] = 1;
    }
    std::vector<char> planned(tasks, 0);
    for (const auto& e : schedule_.events) planned[e.task] = 1;
    for (std::size_t k = 0; k < tasks; ++k) {
      if (!planned[k]) continue;
      ++summary_.payloads;
      if (delivered[k]) {
        ++summary_.delivered;
        for (const auto& e : by_task[k]) out.executed.events.push_back(e);
        continue;
      }
      Undelivered u{static_cast<int>(k), false, holder[k], 0.0, -1};
      if (u.robot >= 0 && down_for_good(u.robot) && robots_[u.robot].next < graph_.robots[u.robot].size()) {
        u.stranded = true;
        for (const auto& w : windows_[u.robot])
          if (!std::isfinite(w.until)) u.since = w.from;
      } else {
        // Who holds it, or who was to pick it up, waits on whom.
        int robot = u.robot;
        for (const auto& e : schedule_.events)
          if (robot < 0 && e.task == static_cast<int>(k)) robot = e.robot;
        if (robot >= 0) u.waits_on = waits_on(robot);
      }
      out.undelivered.push_back(u);
    }
    std::stable_sort(
        out.executed.events.begin(), out.executed.events.end(),
        [](const schedule::ScheduleEvent& a, const schedule::ScheduleEvent& b) { return a.time < b.time; });
    for (const auto& e : out.executed.events)
      if (e.kind == schedule::EventKind::dropoff) out.executed.makespan = std::max(out.executed.makespan, e.time);
    for (std::size_t r = 0; r < n && !summary_.cut_short; ++r)
      if (robots_[r].next < graph_.robots[r].size() && waits_on(static_cast<int>(r)) < 0) ++summary_.deadlocked;

    for (const auto& b : faults_.breakdowns) {
      ++summary_.breakdowns;
      faults_out_.push_back({b.robot, FaultKind::breakdown, b.time, b.duration ? b.time + *b.duration : kInf,
                             out.executed.robots[b.robot].at(b.time), -1});
    }
    for (const auto& c : faults_.closures) {
      ++summary_.closures;
      faults_out_.push_back({-1, FaultKind::closure, c.from, c.until, {}, c.placement});
    }
    std::stable_sort(faults_out_.begin(), faults_out_.end(), [](const FaultRecord& a, const FaultRecord& b) {
      return std::tie(a.start, a.robot) < std::tie(b.start, b.robot);
    });
    out.faults = std::move(faults_out_);
    summary_.planned_makespan = schedule_.makespan;
    summary_.executed_makespan = out.executed.makespan;
    out.summary = summary_;
    return out;
  }

  std::size_t task_count() const {
    std::size_t n = 0;
    for (const auto& e : schedule_.events) n = std::max(n, static_cast<std::size_t>(e.task + 1));
    return n;
  }

  const schedule::Schedule& schedule_;
  const ExecutionGraph& graph_;
  const Faults& faults_;
  std::vector<detail::Timeline> lines_;
  std::vector<std::vector<std::vector<StepRef>>> prereqs_, dependents_;
  std::vector<std::vector<StepTimes>> times_;
  std::vector<std::vector<char>> begun_;
  std::vector<RobotState> robots_;
  std::vector<std::vector<Window>> windows_;
  using Ending = std::tuple<double, int, std::size_t>;
  std::priority_queue<Ending, std::vector<Ending>, std::greater<>> queue_;
  std::vector<FaultRecord> faults_out_;
  ExecutionSummary summary_;
};

}  // namespace

const char* to_string(FaultKind kind) {
  switch (kind) {
    case FaultKind::delay:
      return "delay";
    case FaultKind::breakdown:
      return "breakdown";
    case FaultKind::closure:
      return "closure";
  }
  return "?";
}

Execution execute(const schedule::Schedule& schedule, const ExecutionGraph& graph, const Faults& faults,
                  std::uint64_t seed, const core::StopCondition& stop) {
  return Simulation(schedule, graph, faults, seed).run(stop);
}

}  // namespace itplan::execution
