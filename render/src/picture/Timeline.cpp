// The schedule as a chart: one row per robot, time to the right; driving in
// the robot's type colour, waiting grey, carrying outlined in the task's
// colour, each hand-off as a bar on the giver's row and on the receiver's
// joined by a connector and labelled A1, A2, B1 (task letter, number within
// the task) on both, the makespan as a red line; a legend and the tasks
// below. Times read in seconds under an hour, on a clock (h:mm:ss) from one.
#include "Canvas.hpp"
#include "Labels.hpp"
#include "Palette.hpp"

#include <itplan/core/Numbers.hpp>
#include <itplan/render/Picture.hpp>
#include <itplan/schedule/PlanFacts.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace itplan::render {
namespace {

using geometry::Point2;
using picture::Anchor;
using picture::Canvas;
using picture::Rgb;

constexpr double kRowsLeft = 130, kTop = 50, kRow = 30, kBar = 16, kPlotWidth = 900, kRight = 40;
constexpr double kLegendRow = 20;

std::string seconds(double t) { return picture::time_text(t); }

struct Size {
  double width, height;
};

double horizon_of(const schedule::Schedule& schedule) {
  const double horizon = schedule::horizon(schedule);
  return horizon > 0 ? horizon : 1;  // an empty schedule still gets an axis
}

// The legend's rows (six keys, then one per task) below the axis.
Size size_of(const schedule::Schedule& schedule, const std::vector<scenario::Task>& tasks) {
  const double n = static_cast<double>(schedule.robots.size());
  const double legend = 40 + kLegendRow * (2 + std::ceil(static_cast<double>(tasks.size()) / 3.0));
  return {kRowsLeft + kPlotWidth + kRight, kTop + kRow * n + 40 + legend};
}

void legend(Canvas& c, const scenario::Scenario& s, const std::vector<scenario::Task>& tasks, double top) {
  c.begin("legend");
  double x = kRowsLeft, y = top;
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
  x = kRowsLeft, y += kLegendRow;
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
    if (k % 3 == 0) x = kRowsLeft, y += kLegendRow;
    c.polygon({{{x, y - 5}, {x + 24, y - 5}, {x + 24, y + 5}, {x, y + 5}}}, {picture::task_colour(k), std::nullopt});
    key(picture::task_letter(k) + ": " + tasks[k].name, 300);
  }
  c.end();
}

// Who carries what when: from pickup or receiving to handing on or dropping.
struct Carry {
  double from, to;
  int task;
};
std::map<int, std::vector<Carry>> carrying_of(const schedule::Schedule& schedule) {
  std::map<int, std::vector<Carry>> carrying;
  for (const schedule::Holding& h : schedule::holdings(schedule)) carrying[h.robot].push_back({h.from, h.to, h.task});
  return carrying;
}

// One chart drawn in parts, in the order they stack.
class Chart {
 public:
  Chart(Canvas& c, const scenario::Scenario& s, const schedule::Schedule& schedule,
        const std::vector<scenario::Task>& tasks)
      : c_(c),
        s_(s),
        schedule_(schedule),
        tasks_(tasks),
        horizon_(horizon_of(schedule)),
        scale_(kPlotWidth / horizon_),
        axis_y_(kTop + kRow * static_cast<double>(schedule.robots.size()) + 8) {}

  void draw(const Size& size) {
    background(size);
    axis();
    robot_rows();
    std::map<int, int> numbers;  // hand-offs so far, per task
    for (const auto& e : schedule_.events) {
      if (e.kind == schedule::EventKind::handoff)
        handoff(e, picture::task_letter(static_cast<std::size_t>(e.task)) + std::to_string(++numbers[e.task]));
      else
        pickup_or_dropoff(e);
    }
    makespan();
    handoff_labels(size.width);
    legend(c_, s_, tasks_, axis_y_ + 44);
  }

 private:
  double x(double t) const { return kRowsLeft + t * scale_; }
  static double row_y(std::size_t r) { return kTop + kRow * static_cast<double>(r) + (kRow - kBar) / 2; }

  void background(const Size& size) {
    c_.begin("background");
    c_.polygon({{{0, 0}, {size.width, 0}, {size.width, size.height}, {0, size.height}}}, {Rgb{1, 1, 1}, std::nullopt});
    c_.end();
    c_.text({kRowsLeft, 28}, (s_.name.empty() ? std::string("schedule") : s_.name) + ": robots against time", 15,
            picture::kInk, Anchor::start, true);
  }

  // Axis with round ticks: in seconds, or on a clock when the chart spans an hour.
  void axis() {
    const bool clock = horizon_ >= 3600;
    const double step = clock ? picture::nice_time_step(horizon_ / 8) : picture::nice_step(horizon_ / 8);
    const bool with_seconds = std::fmod(step, 60) != 0;
    c_.begin("axis", clock ? (with_seconds ? "time (h:mm:ss)" : "time (h:mm)") : "time (s)");
    c_.polyline({{x(0), axis_y_}, {x(horizon_), axis_y_}}, {std::nullopt, picture::kInk, 1});
    for (double t = 0; t <= horizon_ + 1e-9; t += step) {
      c_.polyline({{x(t), kTop}, {x(t), axis_y_ + 4}}, {std::nullopt, Rgb{0.85, 0.85, 0.85}, 0.8});
      c_.text({x(t), axis_y_ + 18}, clock ? picture::clock_text(t, with_seconds) : seconds(t), 11, picture::kInk,
              Anchor::middle);
    }
    c_.end();
  }

  // Each robot: driving in its type's colour, waiting grey, carrying outlined.
  void robot_rows() {
    auto carrying = carrying_of(schedule_);
    for (std::size_t r = 0; r < schedule_.robots.size(); ++r) {
      const auto* type = s_.find_agent_type(s_.robots[r].type);
      const std::size_t t = type ? static_cast<std::size_t>(type - s_.agent_types.data()) : 0;
      const double y = row_y(r);
      c_.begin("robot-row", s_.robots[r].name);
      c_.text({kRowsLeft - 10, y + kBar - 3}, s_.robots[r].name, 12, picture::kInk, Anchor::end);
      const auto& pts = schedule_.robots[r].points();
      for (std::size_t i = 1; i < pts.size(); ++i) {
        const auto& a = pts[i - 1];
        const auto& b = pts[i];
        const bool moving = a.pose != b.pose;
        const Rgb colour = moving ? picture::type_colour(t) : Rgb{0.82, 0.82, 0.82};
        c_.polygon({{{x(a.t), y}, {x(b.t), y}, {x(b.t), y + kBar}, {x(a.t), y + kBar}}}, {colour, std::nullopt});
      }
      for (const auto& carry : carrying[static_cast<int>(r)]) {
        c_.begin("carrying", tasks_[carry.task].name);
        c_.polygon({{{x(carry.from), y - 2},
                     {x(carry.to), y - 2},
                     {x(carry.to), y + kBar + 2},
                     {x(carry.from), y + kBar + 2}}},
                   {std::nullopt, picture::task_colour(static_cast<std::size_t>(carry.task)), 2.5});
        c_.end();
      }
      c_.end();
    }
  }

  // A bar on the giver's row and the receiver's, joined by a connector.
  void handoff(const schedule::ScheduleEvent& e, const std::string& label) {
    const Rgb colour = picture::task_colour(static_cast<std::size_t>(e.task));
    const double y0 = row_y(static_cast<std::size_t>(e.robot)), y1 = row_y(static_cast<std::size_t>(e.to));
    c_.begin("handoff", tasks_[e.task].name + ": hand-off " + label + ", " + s_.robots[e.robot].name + " to " +
                            s_.robots[e.to].name + " at " + seconds(e.time));
    const double x0 = x(e.time), x1 = std::max(x(e.time + e.duration), x0 + 3);
    const double mid = 0.5 * (x0 + x1);
    // The connector first, so that the bars sit on it; it passes the rows between, which take no part.
    c_.polyline({{mid, y0 + kBar / 2}, {mid, y1 + kBar / 2}}, {std::nullopt, colour, 1.6, 1.0, true});
    for (const double y : {y0, y1})
      c_.polygon({{{x0, y - 1}, {x1, y - 1}, {x1, y + kBar + 1}, {x0, y + kBar + 1}}},
                 {picture::kHandoff, picture::kInk, 1});
    c_.end();
    for (const int r : {e.robot, e.to}) labels_.push_back({label, mid, static_cast<std::size_t>(r), e.task});
  }

  // The hand-offs' labels, drawn over everything else so that nothing cuts
  // them: each on a tab of the hand-off colour as wide as its text, moved
  // right past an earlier one on its row and kept inside the picture.
  void handoff_labels(double width) {
    constexpr double kSize = 10, kPad = 2;
    std::map<std::size_t, double> free_from;  // row -> the first x no label takes
    for (const auto& l : labels_) {
      const double w = picture::text_width(l.text, kSize, true) + 2 * kPad;
      double left = std::clamp(l.x - w / 2, 1.0, width - w - 1);
      if (const auto taken = free_from.find(l.row); taken != free_from.end())
        left = std::min(std::max(left, taken->second + 1), width - w - 1);
      free_from[l.row] = left + w;
      const double y = row_y(l.row);
      c_.begin("handoff-label", l.text);
      c_.polygon({{{left, y + 1}, {left + w, y + 1}, {left + w, y + kBar - 1}, {left, y + kBar - 1}}},
                 {picture::kHandoff, picture::task_colour(static_cast<std::size_t>(l.task)), 1});
      c_.text({left + w / 2, y + kBar - 4}, l.text, kSize, picture::kInk, Anchor::middle, true);
      c_.end();
    }
  }

  // A triangle above the row: white for a pickup, the task's colour for a dropoff.
  void pickup_or_dropoff(const schedule::ScheduleEvent& e) {
    const Rgb colour = picture::task_colour(static_cast<std::size_t>(e.task));
    const double y = row_y(static_cast<std::size_t>(e.robot));
    const bool pickup = e.kind == schedule::EventKind::pickup;
    c_.begin(pickup ? "pickup" : "dropoff", tasks_[e.task].name + ": " + (pickup ? "pickup by " : "dropoff by ") +
                                                s_.robots[e.robot].name + " at " + seconds(e.time));
    c_.polygon({{{x(e.time), y - 3}, {x(e.time) - 5, y - 11}, {x(e.time) + 5, y - 11}}},
               {pickup ? Rgb{1, 1, 1} : colour, picture::kInk, 1.2});
    c_.end();
  }

  void makespan() {
    const double m = schedule_.makespan;
    if (!(m > 0)) return;
    c_.begin("makespan", "makespan " + seconds(m));
    c_.polyline({{x(m), kTop - 8}, {x(m), axis_y_}}, {std::nullopt, picture::kProblem, 2, 1.0, true});
    c_.text({x(m), kTop - 12}, "makespan " + (m < 3600 ? core::fixed_text(m, 2) + " s" : picture::clock_text(m)), 12,
            picture::kProblem, Anchor::end, true);
    c_.end();
  }

  struct Label {
    std::string text;
    double x;
    std::size_t row;
    int task;
  };

  Canvas& c_;
  const scenario::Scenario& s_;
  const schedule::Schedule& schedule_;
  const std::vector<scenario::Task>& tasks_;
  const double horizon_, scale_, axis_y_;
  std::vector<Label> labels_;  // the hand-offs', drawn last
};

void draw(Canvas& c, const scenario::Scenario& s, const schedule::Schedule& schedule,
          const std::vector<scenario::Task>& tasks, const Size& size) {
  Chart(c, s, schedule, tasks).draw(size);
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

}  // namespace itplan::render
