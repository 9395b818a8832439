#include <itplan/run/Simulation.hpp>
#include <itplan/schedule/PlanFacts.hpp>

#include <itplan/Error.hpp>
#include <itplan/core/Numbers.hpp>
#include <itplan/core/Rng.hpp>
#include <itplan/geometry/World.hpp>
#include <itplan/io/CsvField.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

namespace itplan::run {
namespace {

// Draws until a point some type with a robot can stand at; bounded, so a
// world where nobody can stand anywhere gives up.
std::optional<geometry::Point2> standing_point(const planner::Planner& planner, const std::set<int>& types,
                                               core::Rng& rng) {
  const geometry::Bounds& b = planner.scenario().world.bounds;
  for (int attempt = 0; attempt < 10000; ++attempt) {
    const geometry::Point2 p{rng.uniform(b.xmin, b.xmax), rng.uniform(b.ymin, b.ymax)};
    for (const int type : types)
      for (int h = 0; h < 8; ++h)
        if (planner.free_spaces()[type].is_valid({p.x(), p.y(), h * std::numbers::pi / 4})) return p;
  }
  return std::nullopt;
}

const planner::TaskPlan* plan_of(const planner::PlanResult& result, int task) {
  for (const auto& p : result.tasks)
    if (p.task == task) return &p;
  return nullptr;
}

// Tells the session of breakdowns and closures as they happen.
class FaultTeller {
 public:
  FaultTeller(planner::Session& session, const execution::Faults* faults, FaultReplanning& out)
      : session_(session), out_(out) {
    if (!faults) return;
    for (const auto& b : faults->breakdowns) happenings_.push_back({b.time, &b, nullptr});
    for (const auto& c : faults->closures) happenings_.push_back({c.from, nullptr, &c});
    std::stable_sort(happenings_.begin(), happenings_.end(),
                     [](const Happening& a, const Happening& b) { return a.at < b.at; });
  }
  // Everything that happens by `t`, in time order.
  void tell_until(double t, const core::StopCondition& stop) {
    for (; next_ < happenings_.size() && happenings_[next_].at <= t && !stop.expired(); ++next_) {
      const Happening& h = happenings_[next_];
      const double at = std::max(h.at, session_.clock());
      const std::vector<std::vector<int>> before = robots_of_tasks();
      if (h.breakdown) {
        const auto& down = session_.down()[h.breakdown->robot];
        if (down && *down > at) continue;  // down already: the later end stands
        session_.robot_down(
            h.breakdown->robot, at,
            h.breakdown->duration ? std::optional<double>(at + *h.breakdown->duration) : std::optional<double>(), stop);
      } else {
        if (!(h.closure->until > at)) continue;  // over before it could be told
        session_.advance(at);
        session_.close(h.closure->placement, h.closure->from, h.closure->until, stop);
      }
      out_.reaction_s.push_back(session_.replannings().back().seconds);
      const std::vector<std::vector<int>> after = robots_of_tasks();
      for (std::size_t k = 0; k < before.size(); ++k) out_.reassignments += before[k] != after[k];
    }
  }

 private:
  struct Happening {
    double at;
    const execution::Breakdown* breakdown;
    const execution::Closure* closure;
  };
  std::vector<std::vector<int>> robots_of_tasks() const {
    std::vector<std::vector<int>> out;
    for (const auto& plan : session_.plan().tasks) {
      std::vector<int> robots;
      for (const auto& sub : plan.subtasks) robots.push_back(sub.robot);
      out.push_back(std::move(robots));
    }
    return out;
  }
  planner::Session& session_;
  FaultReplanning& out_;
  std::vector<Happening> happenings_;
  std::size_t next_ = 0;
};

}  // namespace

std::vector<scenario::Task> poisson_stream(const planner::Planner& planner, double per_minute, int count,
                                           std::uint64_t seed) {
  core::Rng rng(core::derive_seed(seed, core::SeedStream::arrivals));
  std::set<int> types;
  for (const auto& robot : planner.scenario().robots) types.insert(planner.scenario().agent_type_index(robot.type));
  std::vector<scenario::Task> tasks;
  double t = 0.0;
  for (int i = 0; i < count; ++i) {
    t += -std::log(1.0 - rng.uniform01()) * 60.0 / per_minute;  // exponential gaps
    scenario::Task task;
    task.name = "p" + std::to_string(i + 1);
    task.release = t;
    const auto start = standing_point(planner, types, rng);
    auto goal = standing_point(planner, types, rng);
    for (int k = 0; k < 100 && start && goal && (*goal - *start).norm() < 2 * task.radius; ++k)
      goal = standing_point(planner, types, rng);
    if (!start || !goal) break;  // nowhere to stand: no stream
    task.start = *start;
    task.goal = *goal;
    tasks.push_back(std::move(task));
  }
  return tasks;
}

Simulation simulate(planner::Planner& planner, std::vector<scenario::Task> tasks, const SimulationOptions& options) {
  if (options.window && !(*options.window >= kMinWindow && *options.window <= scenario::ScenarioLimits::max_time))
    throw UsageError("simulate: expected a window from " + core::number_text(kMinWindow) + " to " +
                     core::number_text(scenario::ScenarioLimits::max_time) + " s, found " +
                     core::number_text(*options.window));
  std::stable_sort(tasks.begin(), tasks.end(),
                   [](const scenario::Task& a, const scenario::Task& b) { return a.release < b.release; });
  Simulation sim;
  sim.tasks = tasks;
  std::vector<double> replan_of(tasks.size(), 0.0);
  std::size_t revealed = 0;  // tasks given to the session before the stop
  {
    planner::Session session(planner);
    session.set_improvement_iterations(options.improvement_iterations);
    FaultTeller teller(session, options.told, sim.fault_replanning);
    // Releases together (equal, or in one window) are planned at once: at
    // the release, or when the window closes.
    std::size_t i = 0;
    while (i < tasks.size() && !options.stop.expired()) {
      const double at = options.known_at_start ? 0.0
                        : options.window ? (std::floor(tasks[i].release / *options.window) + 1.0) * *options.window
                                         : tasks[i].release;
      std::size_t j = options.known_at_start ? tasks.size() : i + 1;  // a window holds tasks[i] whatever the rounding
      while (j < tasks.size() && (options.window ? tasks[j].release < at : tasks[j].release == at)) ++j;
      teller.tell_until(at, options.stop);  // what happened before (or at) the arrival, first
      session.add({tasks.begin() + static_cast<std::ptrdiff_t>(i), tasks.begin() + static_cast<std::ptrdiff_t>(j)},
                  std::max(at, session.clock()), options.stop);
      for (std::size_t k = i; k < j; ++k) replan_of[k] = session.replannings().back().seconds;
      i = j;
    }
    revealed = i;
    if (!options.stop.expired()) teller.tell_until(scenario::ScenarioLimits::max_time, options.stop);
    session.finish();
    sim.history = session.history();
    sim.replannings = session.replannings();
  }
  // The reference only when there is time for it: a plan cut short is no reference.
  sim.offline_computed = options.offline && !options.stop.expired();
  if (sim.offline_computed) sim.offline = planner.plan({.tasks = tasks, .stop = options.stop});
  sim.offline_computed = sim.offline_computed && !options.stop.expired();
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const int t = static_cast<int>(i);
    ArrivalRow row;
    row.task = tasks[i].name;
    row.release = tasks[i].release;
    row.replan_s = replan_of[i];
    if (i < revealed) {
      row.pickup = schedule::event_time(sim.history.schedule, t, schedule::EventKind::pickup);
      row.delivered = schedule::event_time(sim.history.schedule, t, schedule::EventKind::dropoff);
      if (row.delivered >= 0) row.service_time = row.delivered - row.release;
      const planner::TaskPlan* plan = plan_of(sim.history, t);
      row.status = plan ? planner::to_string(plan->status) : "unscheduled";
    } else {
      row.status = planner::to_string(planner::Status::timeout);  // never revealed: the run stopped first
    }
    sim.rows.push_back(std::move(row));
  }
  sim.summary = summarise(sim.rows, sim.offline, static_cast<int>(sim.replannings.size()));
  sim.summary.offline_computed = sim.offline_computed;
  if (!sim.offline_computed) sim.summary.offline_delivered = 0, sim.summary.offline_mean_service_s = 0.0;
  if (!sim.offline_computed) sim.summary.service_ratio = 0.0;
  return sim;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double at = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (values[hi] - values[lo]) * (at - static_cast<double>(lo));
}

SimulationSummary summarise(const std::vector<ArrivalRow>& rows, const planner::PlanResult& offline, int replannings) {
  SimulationSummary s;
  s.payloads = static_cast<int>(rows.size());
  s.replannings = replannings;
  std::vector<double> service, replan;
  for (const auto& row : rows) {
    replan.push_back(row.replan_s);
    if (row.delivered < 0) continue;
    ++s.delivered;
    service.push_back(row.service_time);
    s.span_s = std::max(s.span_s, row.delivered);
  }
  if (s.span_s > 0) s.throughput_per_hour = s.delivered * 3600.0 / s.span_s;
  for (const double v : service) s.mean_service_s += v / static_cast<double>(service.size());
  s.p95_service_s = quantile(service, 0.95);
  s.p50_replan_s = quantile(replan, 0.50);
  s.p99_replan_s = quantile(replan, 0.99);
  std::vector<double> offline_service;
  for (std::size_t i = 0; i < offline.queried.size(); ++i) {
    const double d = schedule::event_time(offline.schedule, static_cast<int>(i), schedule::EventKind::dropoff);
    if (d >= 0) offline_service.push_back(d - offline.queried[i].release);
  }
  s.offline_delivered = static_cast<int>(offline_service.size());
  for (const double v : offline_service) s.offline_mean_service_s += v / static_cast<double>(offline_service.size());
  if (s.offline_mean_service_s > 0) s.service_ratio = s.mean_service_s / s.offline_mean_service_s;
  return s;
}

std::string arrivals_csv(const std::vector<ArrivalRow>& rows) {
  std::string out = "task,release,pickup,delivered,service_time,replan_s,status\n";
  // Six decimals whatever the locale (a decimal comma would split the field).
  const auto cell = [](double v) { return v < 0 ? std::string() : core::fixed_text(v, 6); };
  for (const auto& r : rows) {
    out += io::csv_field(r.task) + "," + cell(r.release) + "," + cell(r.pickup) + "," + cell(r.delivered) + "," +
           cell(r.service_time) + "," + cell(r.replan_s) + "," + r.status + "\n";
  }
  return out;
}

std::string summary_json(const SimulationSummary& s) {
  const nlohmann::json j = {{"payloads", s.payloads},
                            {"delivered", s.delivered},
                            {"span_s", s.span_s},
                            {"throughput_per_hour", s.throughput_per_hour},
                            {"mean_service_s", s.mean_service_s},
                            {"p95_service_s", s.p95_service_s},
                            {"p50_replan_s", s.p50_replan_s},
                            {"p99_replan_s", s.p99_replan_s},
                            {"replannings", s.replannings},
                            {"offline",
                             {{"delivered", s.offline_delivered},
                              {"mean_service_s", s.offline_mean_service_s},
                              {"computed", s.offline_computed}}},
                            {"service_ratio", s.service_ratio}};
  return j.dump(2) + "\n";
}

}  // namespace itplan::run
