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
  Simulation(const schedule::Schedule& schedule, const ExecutionGraph& graph, const Faults& faults, std::uint64_t seed,
             Policy policy)
      : schedule_(schedule), graph_(graph), faults_(faults), policy_(policy), lines_(detail::timelines_of(schedule)) {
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
    // The graph's dependencies, then each crossing's turned order (not in force until it is turned).
    deps_ = graph.dependencies;
    active_.assign(deps_.size(), 1);
    crossing_of_.assign(deps_.size(), -1);
    for (std::size_t c = 0; c < graph.crossings.size(); ++c) {
      for (const std::size_t i : graph.crossings[c].keep) crossing_of_.at(i) = static_cast<int>(c);
      deps_.push_back(graph.crossings[c].turn);
      active_.push_back(0);
      crossing_of_.push_back(-1);
    }
    turned_.assign(graph.crossings.size(), 0);
    for (std::size_t i = 0; i < deps_.size(); ++i) {
      prereqs_[deps_[i].step.robot][deps_[i].step.step].push_back(i);
      dependents_[deps_[i].after.robot][deps_[i].after.step].push_back(i);
    }
    blocked_.assign(n, 0);
    holds_.resize(n);
    robots_.resize(n);
    windows_.resize(n);
    for (const auto& b : faults.breakdowns) {
      if (b.robot < 0 || b.robot >= static_cast<int>(n)) throw UsageError("execute: a breakdown of no robot");
      windows_[b.robot].push_back({b.time, b.duration ? b.time + *b.duration : kInf});
      if (policy_ == Policy::reorder) queue_.push({b.time, b.robot, 0, Happening::stopped});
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
      const auto [t, r, s, what] = queue_.top();
      queue_.pop();
      now_ = t;
      if (what == Happening::finished)
        finish(r, s, t);
      else
        stopped(r);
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

  // Where step s of robot r begins a hand-off: the partner and its step
  // that begin it together (the step -1 if the partner has none there);
  // robot -1 elsewhere.
  StepRef joins(int r, std::size_t s) const {
    const Step& step = graph_.robots[r][s];
    if (step.kind != StepKind::handoff) return {};
    const auto& e = schedule_.events[step.event];
    if (step.start != e.time) return {};
    const int partner = e.robot == r ? e.to : e.robot;
    return {partner, graph_.step_starting_at(partner, e.time)};
  }

  bool done(const StepRef& step) const { return times_[step.robot][step.step].end >= 0.0; }
  // A dependency in force that has not yet been met.
  bool pending(std::size_t d) const { return active_[d] && !done(deps_[d].after); }

  bool waits(int r, std::size_t s) const {
    for (const std::size_t d : prereqs_[r][s])
      if (pending(d)) return true;
    return false;
  }

  bool may_begin(int r, std::size_t s) const { return robots_[r].next == s && !begun_[r][s] && !waits(r, s); }

  // When the robot could begin step s, by its own clock and what it waits for.
  double earliest(int r, std::size_t s, double& waited_for_others) const {
    const Step& step = graph_.robots[r][s];
    const double own = std::max(robots_[r].ready, step.start);
    double others = own;
    for (const std::size_t d : prereqs_[r][s])
      if (active_[d]) others = std::max(others, times_[deps_[d].after.robot][deps_[d].after.step].end);
    waited_for_others = others - own;
    return others;
  }

  void try_begin(int r) {
    const std::size_t s = robots_[r].next;
    if (s >= graph_.robots[r].size() || begun_[r][s]) return;
    if (policy_ == Policy::reorder && waits(r, s)) turn_for(r, s);
    blocked_[r] = waits(r, s);
    if (!may_begin(r, s)) return;
    const Step& step = graph_.robots[r][s];
    double waited = 0.0;
    // Never in the past: a turned crossing lets a robot go from when it was turned.
    double start = std::max(earliest(r, s, waited), now_);
    // A hand-off begins for both its robots at once.
    const StepRef joint = joins(r, s);
    const int partner = joint.robot;
    const std::size_t ps = static_cast<std::size_t>(std::max(joint.step, 0));
    if (partner >= 0) {
      if (joint.step < 0 || !may_begin(partner, ps)) return;
      double partner_waited = 0.0;
      start = std::max(start, earliest(partner, ps, partner_waited));
    }
    // Leaving an instant hand-off: it happens once both are there, and not while its dock is closed.
    const bool at_handoff = partner >= 0 || (step.event >= 0 && step.kind != StepKind::handoff);
    for (double before = -1.0; before != start;) {
      before = start;
      start = up_from(r, start);
      if (partner >= 0) start = up_from(partner, start);
      if (at_handoff) start = open_from(schedule_.events[step.event].placement, start);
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
    blocked_[r] = 0;
    times_[r][s].start = start;
    summary_.waiting_s += waited;
    knot(robot, {start, step.start});
    double end = start;
    if (step.kind != StepKind::stand) end = progress(r, step, start, step.kind == StepKind::move);
    if (!std::isfinite(end)) return;  // down for good on the way
    knot(robot, {end, step.end});
    queue_.push({end, r, s, Happening::finished});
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
        holds_[r].push_back({at, at + hold});
        if (policy_ == Policy::reorder) queue_.push({at, r, 0, Happening::stopped});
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
    for (const std::size_t d : dependents_[r][s]) try_begin(deps_[d].step.robot);
  }

  // Robot b has stopped (a delay or a breakdown): those waiting on it may now pass it.
  void stopped(int b) {
    for (std::size_t r = 0; r < robots_.size(); ++r) {
      if (!blocked_[r]) continue;
      const std::size_t s = robots_[r].next;
      for (const std::size_t d : prereqs_[r][s])
        if (pending(d) && deps_[d].after.robot == b) {
          try_begin(static_cast<int>(r));
          break;
        }
    }
  }

  // Policy reorder. Robot a waits at step s only on robots it follows at
  // crossings they have not yet reached: turn those crossings round when
  // each is worth it and the graph stays acyclic. The estimates use only
  // what is known now: where each robot is, whether it is stopped, and for
  // how long a stop lasts on average (a breakdown: until it is reported up).
  void turn_for(int a, std::size_t s) {
    std::vector<int> crossings;
    for (const std::size_t d : prereqs_[a][s]) {
      if (!pending(d)) continue;
      const int c = crossing_of_[d];
      if (c < 0 || turned_[c]) return;  // it waits on something that cannot be turned
      const StepRef& turn = graph_.crossings[c].turn.step;
      if (begun_[turn.robot][turn.step]) return;  // the other is at the crossing already
      if (std::find(crossings.begin(), crossings.end(), c) == crossings.end()) crossings.push_back(c);
    }
    if (crossings.empty() || up_from(a, now_) > now_) return;
    for (const int c : crossings)
      if (!worth_turning(a, s, graph_.crossings[c])) return;
    std::size_t turned = 0;
    for (; turned < crossings.size(); ++turned) {
      set_turned(crossings[turned], true);
      if (closes_cycle(graph_.crossings[crossings[turned]])) break;
    }
    if (turned < crossings.size()) {
      for (std::size_t i = 0; i <= turned; ++i) set_turned(crossings[i], false);
      return;
    }
    summary_.reorders += static_cast<long>(crossings.size());
  }

  void set_turned(int c, bool on) {
    for (const std::size_t i : graph_.crossings[c].keep) active_[i] = !on;
    active_[graph_.dependencies.size() + static_cast<std::size_t>(c)] = on;
    turned_[c] = on;
  }

  // Whether b, late for the crossing, is expected to get there only after
  // a has left it, while a would wait for b under the kept order: then
  // turning it costs b nothing and saves a its wait, as far as is known.
  bool worth_turning(int a, std::size_t s, const Crossing& crossing) const {
    const int b = crossing.first;
    const auto& steps_a = graph_.robots[a];
    const auto& steps_b = graph_.robots[b];
    const double lag_a = std::max(now_, steps_a[s].start) - steps_a[s].start;
    const double lag_b = now_ + expected_hold(b) - planned_time(b);
    double wait_a = 0.0;  // kept: a passes once b has left every step a waits for
    for (const std::size_t i : crossing.keep) {
      const Dependency& d = graph_.dependencies[i];
      if (done(d.after)) continue;
      const double b_leaves = std::max(steps_b[d.after.step].end + lag_b, now_);
      wait_a = std::max(wait_a, b_leaves - (steps_a[d.step.step].start + lag_a));
    }
    const double a_leaves = steps_a[crossing.turn.after.step].end + lag_a;
    const double b_arrives = std::max(steps_b[crossing.turn.step.step].start + lag_b, now_);
    constexpr double eps = 1e-9;
    return wait_a > eps && a_leaves <= b_arrives + eps;
  }

  // Where robot r is in planned time now, by its clock.
  double planned_time(int r) const {
    const auto& knots = robots_[r].knots;
    const auto it = std::upper_bound(knots.begin(), knots.end(), now_, [](double t, const Knot& k) { return t < k.t; });
    if (it == knots.end()) return knots.back().sigma;
    if (it == knots.begin()) return it->sigma;
    const Knot& x = *(it - 1);
    return x.sigma + (now_ - x.t) * (it->sigma - x.sigma) / (it->t - x.t);
  }

  // How much longer robot r is expected to stand still, as far as is known now.
  double expected_hold(int r) const {
    const double up = up_from(r, now_);
    if (up > now_) return up - now_;  // a breakdown says when it is over, or that it is for good
    for (const auto& h : holds_[r])
      if (h.from <= now_ && now_ < h.until) {
        // The rest of a stop uniform in [min, max] that has lasted e so far.
        const double e = now_ - h.from;
        return 0.5 * (std::max(faults_.delays->min, e) + faults_.delays->max) - e;
      }
    return 0.0;
  }

  // Whether, with `crossing` turned, its second robot cannot leave it
  // before the first has entered it: a cycle. Followed from the second
  // robot's last step there back through all it waits on, not yet done.
  bool closes_cycle(const Crossing& crossing) {
    constexpr long kMostSteps = 200000;  // so many to follow: not turned
    const StepRef target = crossing.turn.step;
    std::vector<long> reached(robots_.size(), -1);
    std::vector<StepRef> todo{crossing.turn.after};
    long followed = 0;
    while (!todo.empty()) {
      const StepRef at = todo.back();
      todo.pop_back();
      if (at.robot == target.robot && at.step >= target.step) return true;
      const long from = std::max<long>(reached[at.robot] + 1, static_cast<long>(robots_[at.robot].next));
      for (long s = from; s <= at.step; ++s) {
        if (++followed > kMostSteps) return true;
        for (const std::size_t d : prereqs_[at.robot][s])
          if (pending(d)) todo.push_back(deps_[d].after);
        if (const StepRef joint = joins(at.robot, static_cast<std::size_t>(s)); joint.step >= 0)
          todo.push_back(joint);  // they begin it together
      }
      reached[at.robot] = std::max<long>(reached[at.robot], at.step);
    }
    return false;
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
    if (const int s = graph_.step_starting_at(r, t); s >= 0) return times_[r][s].start;
    if (const int s = graph_.step_ending_at(r, t); s >= 0) return times_[r][s].end;
    return graph_.robots[r].empty() && t == 0.0 ? 0.0 : -1.0;
  }

  // An instant hand-off happens once both robots are there (each leaves
  // only after the other has arrived) and its dock is open; -1 if it never did.
  double instant_handoff_time(const schedule::ScheduleEvent& e) const {
    double t = 0.0;
    for (const int r : {e.robot, e.to}) {
      const int s = graph_.step_ending_at(r, e.time);
      const double arrived = s >= 0 ? times_[r][s].end : actual_time(r, e.time);
      if (arrived < 0.0) return -1.0;
      t = std::max(t, arrived);
    }
    return open_from(e.placement, t);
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
      for (const std::size_t d : prereqs_[r][s])
        if (pending(d)) next = deps_[d].after.robot;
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
    for (std::size_t c = 0; c < turned_.size(); ++c)
      if (turned_[c]) out.turned.push_back(static_cast<int>(c));
    const std::size_t n = robots_.size();
    for (std::size_t r = 0; r < n; ++r) out.executed.robots.push_back(executed_trajectory(static_cast<int>(r)));
    // Events that happened, by task: a payload's events are kept only when it was delivered.
    const std::size_t tasks = task_count();
    std::vector<std::vector<schedule::ScheduleEvent>> by_task(tasks);
    std::vector<char> delivered(tasks, 0);
    std::vector<int> holder(tasks, -1), first_robot(tasks, -1);
    for (const auto& e : schedule_.events) {
      const double t = e.kind == schedule::EventKind::handoff && e.duration == 0.0 ? instant_handoff_time(e)
                                                                                   : actual_time(e.robot, e.time);
      if (first_robot[e.task] < 0) first_robot[e.task] = e.robot;
      out.event_times.push_back(t < 0.0 ? -1.0 : t);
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
        const int robot = u.robot >= 0 ? u.robot : first_robot[k];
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
    sort_faults(faults_out_);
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
  Policy policy_;
  std::vector<detail::Timeline> lines_;
  std::vector<Dependency> deps_;  // the graph's, then each crossing's turned order
  std::vector<char> active_;      // in force
  std::vector<int> crossing_of_;  // the crossing whose order a dependency keeps, or -1
  std::vector<char> turned_;      // by crossing
  std::vector<std::vector<std::vector<std::size_t>>> prereqs_, dependents_;  // dependency indices by step
  std::vector<char> blocked_;                                                // waits on others for its next step
  std::vector<std::vector<Window>> holds_;                                   // each robot's stops by delays
  double now_ = 0.0;
  std::vector<std::vector<StepTimes>> times_;
  std::vector<std::vector<char>> begun_;
  std::vector<RobotState> robots_;
  std::vector<std::vector<Window>> windows_;
  enum class Happening { finished, stopped };  // a step has ended; a robot has stopped (for reorder)
  using Event = std::tuple<double, int, std::size_t, Happening>;
  std::priority_queue<Event, std::vector<Event>, std::greater<>> queue_;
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

void sort_faults(std::vector<FaultRecord>& faults) {
  std::stable_sort(faults.begin(), faults.end(), [](const FaultRecord& a, const FaultRecord& b) {
    return std::tie(a.start, a.robot) < std::tie(b.start, b.robot);
  });
}

const char* to_string(Policy policy) { return policy == Policy::keep ? "keep" : "reorder"; }

Execution execute(const schedule::Schedule& schedule, const ExecutionGraph& graph, const Faults& faults,
                  std::uint64_t seed, Policy policy, const core::StopCondition& stop) {
  return Simulation(schedule, graph, faults, seed, policy).run(stop);
}

}  // namespace itplan::execution
