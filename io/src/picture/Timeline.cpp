// The schedule as a chart: one row per robot, time to the right; driving in
// the robot's type colour, waiting grey, carrying outlined, hand-offs as
// numbered bars joining giver and receiver, the makespan as a red line.
#include "Canvas.hpp"
#include "Palette.hpp"

#include <itplan/io/Picture.hpp>

#include <algorithm>
#include <cstdio>
#include <map>

namespace itplan::io {
namespace {

using geometry::Point2;
using picture::Anchor;
using picture::Rgb;

constexpr double kLeft = 130, kTop = 50, kRow = 30, kBar = 16, kPlotWidth = 900, kRight = 40;

std::string seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", t);
  return buf;
}

}  // namespace

std::string timeline_svg(const scenario::Scenario& s, const schedule::Schedule& schedule) {
  return timeline_svg(s, schedule, s.tasks);
}

std::string timeline_svg(const scenario::Scenario& s, const schedule::Schedule& schedule,
                         const std::vector<scenario::Task>& tasks) {
  const std::size_t n = schedule.robots.size();
  double horizon = schedule.makespan;
  for (const auto& t : schedule.robots) horizon = std::max(horizon, t.end_time());
  for (const auto& e : schedule.events) horizon = std::max(horizon, e.time + e.duration);
  if (!(horizon > 0)) horizon = 1;
  const double scale = kPlotWidth / horizon;
  const double height = kTop + kRow * static_cast<double>(n) + 60;
  picture::SvgCanvas c(kLeft + kPlotWidth + kRight, height,
                       "itplan timeline: " + (s.name.empty() ? std::string("scenario") : s.name));
  const auto x = [&](double t) { return kLeft + t * scale; };
  const auto row_y = [&](std::size_t r) { return kTop + kRow * static_cast<double>(r) + (kRow - kBar) / 2; };

  c.begin("background");
  c.polygon({{{0, 0}, {kLeft + kPlotWidth + kRight, 0}, {kLeft + kPlotWidth + kRight, height}, {0, height}}},
            {Rgb{1, 1, 1}, std::nullopt});
  c.end();
  c.text({kLeft, 28}, (s.name.empty() ? std::string("schedule") : s.name) + ": robots against time", 15, picture::kInk,
         Anchor::start, true);

  // Axis with round ticks.
  const double step = picture::nice_step(horizon / 8);
  const double axis_y = kTop + kRow * static_cast<double>(n) + 8;
  c.begin("axis");
  c.polyline({{x(0), axis_y}, {x(horizon), axis_y}}, {std::nullopt, picture::kInk, 1});
  for (double t = 0; t <= horizon + 1e-9; t += step) {
    c.polyline({{x(t), kTop}, {x(t), axis_y + 4}}, {std::nullopt, Rgb{0.85, 0.85, 0.85}, 0.8});
    c.text({x(t), axis_y + 18}, seconds(t), 11, picture::kInk, Anchor::middle);
  }
  c.end();

  // Who carries when: from pickup or receiving to handing on or dropping.
  std::map<int, std::vector<std::pair<double, double>>> carrying;
  std::map<int, std::pair<int, double>> holder;  // task -> robot, since
  for (const auto& e : schedule.events) {
    if (e.kind == schedule::EventKind::pickup) holder[e.task] = {e.robot, e.time};
    if (e.kind == schedule::EventKind::handoff || e.kind == schedule::EventKind::dropoff) {
      const auto& [robot, since] = holder[e.task];
      carrying[robot].push_back({since, e.time});
      if (e.kind == schedule::EventKind::handoff) holder[e.task] = {e.to, e.time + e.duration};
    }
  }

  for (std::size_t r = 0; r < n; ++r) {
    const auto* type = s.find_agent_type(s.robots[r].type);
    const std::size_t t = type ? static_cast<std::size_t>(type - s.agent_types.data()) : 0;
    const double y = row_y(r);
    c.begin("robot-row", s.robots[r].name);
    c.text({kLeft - 10, y + kBar - 3}, s.robots[r].name, 12, picture::kInk, Anchor::end);
    const auto& pts = schedule.robots[r].points();
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const auto& a = pts[i - 1];
      const auto& b = pts[i];
      const bool moving = a.pose != b.pose;
      const Rgb colour = moving ? picture::type_colour(t) : Rgb{0.82, 0.82, 0.82};
      c.polygon({{{x(a.t), y}, {x(b.t), y}, {x(b.t), y + kBar}, {x(a.t), y + kBar}}}, {colour, std::nullopt});
    }
    for (const auto& [from, to] : carrying[static_cast<int>(r)]) {
      c.begin("carrying");
      c.polygon({{{x(from), y - 2}, {x(to), y - 2}, {x(to), y + kBar + 2}, {x(from), y + kBar + 2}}},
                {std::nullopt, picture::kInk, 2});
      c.end();
    }
    c.end();
  }

  std::map<int, int> numbers;  // per task
  for (const auto& e : schedule.events) {
    const std::string task = tasks[e.task].name;
    if (e.kind == schedule::EventKind::handoff) {
      const int number = ++numbers[e.task];
      const double y0 = row_y(static_cast<std::size_t>(e.robot)), y1 = row_y(static_cast<std::size_t>(e.to));
      c.begin("handoff", task + ": hand-off " + std::to_string(number) + ", " + s.robots[e.robot].name + " to " +
                             s.robots[e.to].name + " at " + seconds(e.time));
      const double top = std::min(y0, y1) + kBar / 2, bottom = std::max(y0, y1) + kBar / 2;
      c.polygon(
          {{{x(e.time), top}, {x(e.time + e.duration), top}, {x(e.time + e.duration), bottom}, {x(e.time), bottom}}},
          {picture::kHandoff, picture::kInk, 1, 0.85});
      c.circle({x(e.time + e.duration / 2), 0.5 * (top + bottom)}, 8, {Rgb{1, 1, 1}, picture::kInk, 1.2});
      c.text({x(e.time + e.duration / 2), 0.5 * (top + bottom) + 4}, std::to_string(number), 10, picture::kInk,
             Anchor::middle, true);
      c.end();
    } else {
      const double y = row_y(static_cast<std::size_t>(e.robot));
      const bool pickup = e.kind == schedule::EventKind::pickup;
      c.begin(pickup ? "pickup" : "dropoff", task + ": " + (pickup ? "pickup by " : "dropoff by ") +
                                                 s.robots[e.robot].name + " at " + seconds(e.time));
      c.polygon({{{x(e.time), y - 3}, {x(e.time) - 5, y - 11}, {x(e.time) + 5, y - 11}}},
                {pickup ? Rgb{1, 1, 1} : picture::kInk, picture::kInk, 1.2});
      c.end();
    }
  }

  if (schedule.makespan > 0) {
    c.begin("makespan", "makespan " + seconds(schedule.makespan));
    c.polyline({{x(schedule.makespan), kTop - 8}, {x(schedule.makespan), axis_y}},
               {std::nullopt, picture::kProblem, 2, 1.0, true});
    char label[48];
    std::snprintf(label, sizeof label, "makespan %.2f s", schedule.makespan);
    c.text({x(schedule.makespan), kTop - 12}, label, 12, picture::kProblem, Anchor::end, true);
    c.end();
  }
  return c.str();
}

}  // namespace itplan::io
