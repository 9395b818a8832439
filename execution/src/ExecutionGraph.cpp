#include <itplan/execution/ExecutionGraph.hpp>

#include "SpaceConflicts.hpp"
#include "Timeline.hpp"

#include <itplan/Error.hpp>

#include <algorithm>
#include <optional>
#include <tuple>

namespace itplan::execution {
namespace {

// A precedence's two cuts, moved out of standing stretches (where the pose,
// and so every conflict, is the same): the waiting robot's to where it
// starts moving, the awaited robot's to where it stopped. Neither moves
// later than the other in planned time, so the order the proof needs holds.
struct Cut {
  int robot;
  double depart;  // the waiting robot's
  int after;
  double arrive;  // the awaited robot's
};

std::optional<Cut> cut_of(const detail::Precedence& p, const std::vector<detail::Timeline>& lines, double h) {
  const auto& a = lines[p.robot];
  const auto& b = lines[p.after];
  double depart = (static_cast<double>(p.k) - 0.5) * h;
  if (const auto* s = a.standing_around(depart)) depart = s->t1;
  if (!(depart < a.end())) return std::nullopt;  // it waits where it stands for good: nothing to hold back
  double arrive = std::min((static_cast<double>(p.l) + 0.5) * h, b.end());
  if (const auto* s = b.standing_around(arrive)) arrive = s->t0;
  if (!(arrive > 0.0)) return std::nullopt;  // there from the start
  return Cut{p.robot, depart, p.after, arrive};
}

// The robot's hand-offs: the schedule events in which it gives or takes a payload.
std::vector<int> handoffs_of(const std::vector<schedule::ScheduleEvent>& events, int robot) {
  std::vector<int> out;
  for (std::size_t e = 0; e < events.size(); ++e)
    if (events[e].kind == schedule::EventKind::handoff && (events[e].robot == robot || events[e].to == robot))
      out.push_back(static_cast<int>(e));
  return out;
}

std::vector<Step> steps_of(const detail::Timeline& line, std::vector<double> cuts,
                           const std::vector<schedule::ScheduleEvent>& events, int robot) {
  const std::vector<int> handoffs = handoffs_of(events, robot);
  const double end = line.end();
  for (const auto& s : line.standing) cuts.insert(cuts.end(), {s.t0, s.t1});
  cuts.push_back(0.0);
  cuts.push_back(end);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::vector<Step> steps;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    Step step{cuts[i], cuts[i + 1], StepKind::move, -1};
    const double mid = 0.5 * (step.start + step.end);
    if (line.standing_around(mid)) step.kind = StepKind::stand;
    for (const int e : handoffs) {
      if (events[e].time <= step.start && step.end <= events[e].time + events[e].duration) {
        step.kind = StepKind::handoff;
        step.event = e;
      }
      if (events[e].duration == 0.0 && events[e].time == step.start) step.event = e;  // it leaves an instant one
    }
    steps.push_back(step);
  }
  return steps;
}

int index_starting_at(const std::vector<Step>& steps, double t) {
  const auto it = std::lower_bound(steps.begin(), steps.end(), t, [](const Step& s, double v) { return s.start < v; });
  return it != steps.end() && it->start == t ? static_cast<int>(it - steps.begin()) : -1;
}

int index_ending_at(const std::vector<Step>& steps, double t) {
  const auto it = std::lower_bound(steps.begin(), steps.end(), t, [](const Step& s, double v) { return s.end < v; });
  return it != steps.end() && it->end == t ? static_cast<int>(it - steps.begin()) : -1;
}

bool by_step(const Dependency& x, const Dependency& y) {
  return std::tie(x.step.robot, x.step.step, x.after.robot, x.after.step, x.kind) <
         std::tie(y.step.robot, y.step.step, y.after.robot, y.after.step, y.kind);
}

// A space dependency and the meeting whose order it keeps.
struct Kept {
  Dependency dependency;
  int meeting;
};

// The meetings that can be turned round alone: their kept order is
// dependencies of their own, and their turned order one dependency.
std::vector<Crossing> crossings_of(const std::vector<Dependency>& deps, const std::vector<detail::Meeting>& meetings,
                                   const std::vector<Kept>& kept,
                                   const std::vector<std::optional<Dependency>>& turned) {
  std::vector<std::vector<std::size_t>> keep(meetings.size());
  std::vector<int> owner(deps.size(), -1);  // the meeting, or -2 for several
  for (const auto& k : kept) {
    const auto i =
        static_cast<std::size_t>(std::lower_bound(deps.begin(), deps.end(), k.dependency, by_step) - deps.begin());
    owner[i] = owner[i] == -1 || owner[i] == k.meeting ? k.meeting : -2;
    keep[k.meeting].push_back(i);
  }
  std::vector<Crossing> out;
  for (std::size_t m = 0; m < meetings.size(); ++m) {
    auto& mine = keep[m];
    if (!turned[m] || mine.empty()) continue;
    std::sort(mine.begin(), mine.end());
    mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
    if (std::any_of(mine.begin(), mine.end(), [&](std::size_t i) { return owner[i] != static_cast<int>(m); })) continue;
    out.push_back({meetings[m].after, meetings[m].robot, std::move(mine), *turned[m]});
  }
  return out;
}

}  // namespace

const char* to_string(StepKind kind) {
  switch (kind) {
    case StepKind::move:
      return "move";
    case StepKind::stand:
      return "stand";
    case StepKind::handoff:
      return "handoff";
  }
  return "?";
}

const char* to_string(DependencyKind kind) { return kind == DependencyKind::space ? "space" : "handoff"; }

std::size_t ExecutionGraph::step_count() const {
  std::size_t n = 0;
  for (const auto& r : robots) n += r.size();
  return n;
}

int ExecutionGraph::step_starting_at(int robot, double t) const { return index_starting_at(robots.at(robot), t); }

int ExecutionGraph::step_ending_at(int robot, double t) const { return index_ending_at(robots.at(robot), t); }

ExecutionGraph execution_graph(const schedule::Schedule& schedule, const std::vector<schedule::Mover>& movers,
                               double time_step, ExecutionGraphCache* cache) {
  if (!(time_step > 0.0)) throw UsageError("execution_graph: the time step must be positive");
  if (movers.size() != schedule.robots.size())
    throw UsageError("execution_graph: one mover per robot of the schedule is needed");
  ExecutionGraph graph;
  graph.time_step = time_step;
  const std::vector<detail::Timeline> lines = detail::timelines_of(schedule);
  std::vector<schedule::Trajectory> trajectories;
  for (const auto& line : lines) trajectories.push_back(line.trajectory);
  const detail::SpaceOrder order =
      detail::space_order(trajectories, movers, time_step, graph.stats, cache ? cache->state() : nullptr);

  std::vector<Cut> cuts;  // with the meeting whose order each keeps
  std::vector<int> cut_meeting;
  std::vector<std::vector<double>> cut_times(lines.size());
  auto add_cut = [&](const detail::Precedence& p, int meeting) {
    const auto c = cut_of(p, lines, time_step);
    if (!c) return false;
    cuts.push_back(*c);
    cut_meeting.push_back(meeting);
    cut_times[c->robot].push_back(c->depart);
    cut_times[c->after].push_back(c->arrive);
    return true;
  };
  for (const auto& p : order.precedences) add_cut(p, p.meeting);
  // The turned orders' cuts, one past the kept ones, by meeting.
  const std::size_t kept_cuts = cuts.size();
  std::vector<int> turned_cut(order.meetings.size(), -1);
  for (std::size_t m = 0; m < order.meetings.size(); ++m)
    if (order.meetings[m].turnable() && add_cut(order.meetings[m].turned(), static_cast<int>(m)))
      turned_cut[m] = static_cast<int>(cuts.size()) - 1;
  for (const auto& e : schedule.events) {
    if (e.robot >= 0) cut_times[e.robot].push_back(e.time);
    if (e.kind == schedule::EventKind::handoff && e.to >= 0) {
      cut_times[e.robot].push_back(e.time + e.duration);
      cut_times[e.to].push_back(e.time);
      cut_times[e.to].push_back(e.time + e.duration);
    }
  }
  for (std::size_t r = 0; r < lines.size(); ++r)
    graph.robots.push_back(lines[r].end() > 0.0
                               ? steps_of(lines[r], std::move(cut_times[r]), schedule.events, static_cast<int>(r))
                               : std::vector<Step>{});

  auto& deps = graph.dependencies;
  auto dependency_of = [&](const Cut& c) -> std::optional<Dependency> {
    const int i = index_starting_at(graph.robots[c.robot], c.depart);
    const int j = index_ending_at(graph.robots[c.after], c.arrive);
    if (i < 0 || j < 0) return std::nullopt;
    return Dependency{{c.robot, i}, {c.after, j}, DependencyKind::space};
  };
  std::vector<Kept> kept;
  for (std::size_t c = 0; c < kept_cuts; ++c)
    if (const auto d = dependency_of(cuts[c])) {
      deps.push_back(*d);
      kept.push_back({*d, cut_meeting[c]});
    }
  std::vector<std::optional<Dependency>> turned(order.meetings.size());
  for (std::size_t m = 0; m < order.meetings.size(); ++m)
    if (turned_cut[m] >= 0) turned[m] = dependency_of(cuts[static_cast<std::size_t>(turned_cut[m])]);
  // A hand-off: each robot begins it once the other has arrived, and leaves once the other has done it.
  for (const auto& e : schedule.events) {
    if (e.kind != schedule::EventKind::handoff || e.robot < 0 || e.to < 0) continue;
    const auto& g = graph.robots[e.robot];
    const auto& r = graph.robots[e.to];
    const int g_first = index_starting_at(g, e.time), r_first = index_starting_at(r, e.time);
    const int g_last = index_ending_at(g, e.time + e.duration), r_last = index_ending_at(r, e.time + e.duration);
    // Where one's steps end at the hand-off (a giver with nothing after it), the other still waits for it.
    const int g_arrives = index_ending_at(g, e.time), r_arrives = index_ending_at(r, e.time);
    if (g_first >= 0 && r_arrives >= 0)
      deps.push_back({{e.robot, g_first}, {e.to, r_arrives}, DependencyKind::handoff});
    if (r_first >= 0 && g_arrives >= 0)
      deps.push_back({{e.to, r_first}, {e.robot, g_arrives}, DependencyKind::handoff});
    if (e.duration > 0.0 && g_last >= 0 && r_last >= 0) {
      if (g_last + 1 < static_cast<int>(g.size()))
        deps.push_back({{e.robot, g_last + 1}, {e.to, r_last}, DependencyKind::handoff});
      if (r_last + 1 < static_cast<int>(r.size()))
        deps.push_back({{e.to, r_last + 1}, {e.robot, g_last}, DependencyKind::handoff});
    }
  }
  std::sort(deps.begin(), deps.end(), by_step);
  deps.erase(std::unique(deps.begin(), deps.end()), deps.end());
  graph.crossings = crossings_of(deps, order.meetings, kept, turned);
  return graph;
}

}  // namespace itplan::execution
