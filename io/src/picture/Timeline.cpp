// The schedule as a chart: one row per robot, time to the right; driving in
// the robot's type colour, waiting grey, carrying outlined in the task's
// colour, each hand-off as a bar on the giver's row and on the receiver's
// joined by a connector and labelled A1, A2, B1 (task letter, number within
// the task), the makespan as a red line; a legend and the tasks below.
#include "Canvas.hpp"
#include "Palette.hpp"

#include <itplan/io/Picture.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace itplan::io {
namespace {

using geometry::Point2;
using picture::Anchor;
using picture::Canvas;
using picture::Rgb;

constexpr double kLeft = 130, kTop = 50, kRow = 30, kBar = 16, kPlotWidth = 900, kRight = 40;
constexpr double kLegendRow = 20;

std::string seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", t);
  return buf;
}

struct Size {
  double width, height;
};

double horizon_of(const schedule::Schedule& schedule) {
  double horizon = schedule.makespan;
  for (const auto& t : schedule.robots) horizon = std::max(horizon, t.end_time());
  for (const auto& e : schedule.events) horizon = std::max(horizon, e.time + e.duration);
  return horizon > 0 ? horizon : 1;
}

// The legend's rows (six keys, then one per task) below the axis.
Size size_of(const schedule::Schedule& schedule, const std::vector<scenario::Task>& tasks) {
  const double n = static_cast<double>(schedule.robots.size());
  const double legend = 40 + kLegendRow * (2 + std::ceil(static_cast<double>(tasks.size()) / 3.0));
  return {kLeft + kPlotWidth + kRight, kTop + kRow * n + 40 + legend};
}

void legend(Canvas& c, const scenario::Scenario& s, const std::vector<scenario::Task>& tasks, double top) {
  c.begin("legend");
  double x = kLeft, y = top;
  const auto key = [&](const std::string& label, double width) {
    c.text({x + 30, y + 4}, label, 11, picture::kInk);
    x += width;
  };
  for (std::size_t t = 0; t < s.agent_types.size() && t < 4; ++t) {
    c.polygon({{{x, y - 6}, {x + 24, y - 6}, {x + 24, y + 6}, {x, y + 6}}}, {picture::type_colour(t), std::nullopt});
    key(s.agent_types[t].name + " driving", 150);
  }
  c.polygon({{{x, y - 6}, {x + 24, y - 6}, {x + 24, y + 6}, {x, y + 6}}}, {Rgb{0.82, 0.82, 0.82}, std::nullopt});
  key("waiting", 110);
  x = kLeft, y += kLegendRow;
  c.polygon({{{x, y - 7}, {x + 24, y - 7}, {x + 24, y + 7}, {x, y + 7}}}, {std::nullopt, picture::kInk, 2});
  key("carrying (outline: task)", 200);
  c.polygon({{{x + 4, y - 6}, {x + 20, y - 6}, {x + 20, y + 6}, {x + 4, y + 6}}},
            {picture::kHandoff, picture::kInk, 1});
  key("hand-off A1: on giver and receiver", 260);
  c.polygon({{{x + 12, y + 4}, {x + 7, y - 4}, {x + 17, y - 4}}}, {Rgb{1, 1, 1}, picture::kInk, 1.2});
  key("pickup", 90);
  c.polygon({{{x + 12, y + 4}, {x + 7, y - 4}, {x + 17, y - 4}}}, {picture::kInk, picture::kInk, 1.2});
  key("dropoff", 90);
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    if (k % 3 == 0) x = kLeft, y += kLegendRow;
    c.polygon({{{x, y - 5}, {x + 24, y - 5}, {x + 24, y + 5}, {x, y + 5}}}, {picture::task_colour(k), std::nullopt});
    key(picture::task_letter(k) + ": " + tasks[k].name, 300);
  }
  c.end();
}

void draw(Canvas& c, const scenario::Scenario& s, const schedule::Schedule& schedule,
          const std::vector<scenario::Task>& tasks, const Size& size) {
  const std::size_t n = schedule.robots.size();
  const double horizon = horizon_of(schedule);
  const double scale = kPlotWidth / horizon;
  const auto x = [&](double t) { return kLeft + t * scale; };
  const auto row_y = [&](std::size_t r) { return kTop + kRow * static_cast<double>(r) + (kRow - kBar) / 2; };

  c.begin("background");
  c.polygon({{{0, 0}, {size.width, 0}, {size.width, size.height}, {0, size.height}}}, {Rgb{1, 1, 1}, std::nullopt});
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

  // Who carries what when: from pickup or receiving to handing on or dropping.
  struct Carry {
    double from, to;
    int task;
  };
  std::map<int, std::vector<Carry>> carrying;
  std::map<int, std::pair<int, double>> holder;  // task -> robot, since
  for (const auto& e : schedule.events) {
    if (e.kind == schedule::EventKind::pickup) holder[e.task] = {e.robot, e.time};
    if (e.kind == schedule::EventKind::handoff || e.kind == schedule::EventKind::dropoff) {
      const auto& [robot, since] = holder[e.task];
      carrying[robot].push_back({since, e.time, e.task});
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
    for (const auto& carry : carrying[static_cast<int>(r)]) {
      c.begin("carrying", tasks[carry.task].name);
      c.polygon(
          {{{x(carry.from), y - 2}, {x(carry.to), y - 2}, {x(carry.to), y + kBar + 2}, {x(carry.from), y + kBar + 2}}},
          {std::nullopt, picture::task_colour(static_cast<std::size_t>(carry.task)), 2.5});
      c.end();
    }
    c.end();
  }

  std::map<int, int> numbers;  // per task
  for (const auto& e : schedule.events) {
    const std::string task = tasks[e.task].name;
    const Rgb colour = picture::task_colour(static_cast<std::size_t>(e.task));
    if (e.kind == schedule::EventKind::handoff) {
      const std::string label =
          picture::task_letter(static_cast<std::size_t>(e.task)) + std::to_string(++numbers[e.task]);
      const double y0 = row_y(static_cast<std::size_t>(e.robot)), y1 = row_y(static_cast<std::size_t>(e.to));
      c.begin("handoff", task + ": hand-off " + label + ", " + s.robots[e.robot].name + " to " + s.robots[e.to].name +
                             " at " + seconds(e.time));
      const double x0 = x(e.time), x1 = std::max(x(e.time + e.duration), x0 + 3);
      const double mid = 0.5 * (x0 + x1);
      // The connector first, so that the bars sit on it; it passes the rows between, which take no part.
      c.polyline({{mid, y0 + kBar / 2}, {mid, y1 + kBar / 2}}, {std::nullopt, colour, 1.6, 1.0, true});
      for (const double y : {y0, y1})
        c.polygon({{{x0, y - 1}, {x1, y - 1}, {x1, y + kBar + 1}, {x0, y + kBar + 1}}},
                  {picture::kHandoff, picture::kInk, 1});
      c.text({mid, y0 + kBar - 4}, label, 10, picture::kInk, Anchor::middle, true);
      c.end();
    } else {
      const double y = row_y(static_cast<std::size_t>(e.robot));
      const bool pickup = e.kind == schedule::EventKind::pickup;
      c.begin(pickup ? "pickup" : "dropoff", task + ": " + (pickup ? "pickup by " : "dropoff by ") +
                                                 s.robots[e.robot].name + " at " + seconds(e.time));
      c.polygon({{{x(e.time), y - 3}, {x(e.time) - 5, y - 11}, {x(e.time) + 5, y - 11}}},
                {pickup ? Rgb{1, 1, 1} : colour, picture::kInk, 1.2});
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
  legend(c, s, tasks, axis_y + 44);
}

}  // namespace

std::string timeline_svg(const scenario::Scenario& s, const schedule::Schedule& schedule) {
  return timeline_svg(s, schedule, s.tasks);
}

std::string timeline_svg(const scenario::Scenario& s, const schedule::Schedule& schedule,
                         const std::vector<scenario::Task>& tasks) {
  const Size size = size_of(schedule, tasks);
  picture::SvgCanvas c(size.width, size.height,
                       "itplan timeline: " + (s.name.empty() ? std::string("scenario") : s.name));
  draw(c, s, schedule, tasks, size);
  return c.str();
}

std::string timeline_png(const scenario::Scenario& s, const schedule::Schedule& schedule,
                         const std::vector<scenario::Task>& tasks) {
  const Size size = size_of(schedule, tasks);
  picture::PngCanvas c(size.width, size.height);
  draw(c, s, schedule, tasks, size);
  return c.png();
}

}  // namespace itplan::io
