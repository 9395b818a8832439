#include "SpaceConflicts.hpp"

#include <itplan/geometry/FootprintDistance.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <tuple>
#include <unordered_map>

namespace itplan::execution::detail {
namespace {

constexpr long long kForever = std::numeric_limits<long long>::max() / 4;
// Samples a chunk holds at most: its runs are compared with another chunk's all against all.
constexpr std::size_t kChunkRuns = 24;
// How far ahead in planned time one wait may stand in for the staircase's next ones.
constexpr double kMergeSeconds = 0.5;

// Consecutive samples at one pose, k = lo..hi (a robot's last run lasts forever).
struct Run {
  long long lo, hi;
  geometry::Pose2 pose;
};

// A run of `robot` from sample k to k_last in conflict with `after`'s
// samples l_first..l, all before k.
struct Found {
  int robot;
  long long k, k_last;
  int after;
  long long l_first, l;
};

struct Chunk {
  int robot;
  std::size_t first, last;  // runs [first, last)
  double x0, y0, x1, y1;    // the samples' box grown by the robot's reach
};

// The samples at every k h, as runs of one pose. A stretch where the robot
// stands (before its first point, or between two points of one pose) is
// passed at once: a session's live part begins hours into the day, and a
// robot may wait long between motions.
std::vector<Run> runs_of(const schedule::Trajectory& trajectory, double h) {
  std::vector<Run> runs;
  const auto& p = trajectory.points();
  const double end = trajectory.end_time();
  const long long samples = end > 0.0 ? static_cast<long long>(std::ceil(end / h)) : 0;
  std::size_t a = 0;  // the last point at or before the sample
  for (long long k = 0; k <= samples; ++k) {
    const double t = static_cast<double>(k) * h;
    const geometry::Pose2 pose = trajectory.at(t);
    if (!runs.empty() && runs.back().pose == pose)
      runs.back().hi = k;
    else
      runs.push_back({k, k, pose});
    while (a + 1 < p.size() && p[a + 1].t <= t) ++a;
    const double until = t < p.front().t                                  ? p.front().t
                         : a + 1 < p.size() && p[a].pose == p[a + 1].pose ? p[a + 1].t
                                                                          : t;
    // Every sample before `until` is this pose (the one at it may not be: a jump).
    const long long last = std::min(samples, static_cast<long long>(std::ceil(until / h)) - 1);
    if (last > k) {
      runs.back().hi = last;
      k = last;
    }
  }
  runs.back().hi = kForever;
  return runs;
}

class Finder {
 public:
  Finder(const std::vector<schedule::Trajectory>& robots, const std::vector<schedule::Mover>& movers, double h,
         ExecutionGraphStats& stats)
      : movers_(movers), h_(h), stats_(stats) {
    double growth = 0.0;
    for (const auto& m : movers) growth = std::max(growth, m.radius + 0.5 * h * m.point_speed);
    extent_ = std::max(4.0 * growth, 1.0);
    cell_ = extent_ + 2.0 * growth;
    for (std::size_t r = 0; r < robots.size(); ++r) {
      runs_.push_back(runs_of(robots[r], h));
      stats_.samples += static_cast<long>(runs_.back().size());
      chunk(static_cast<int>(r));
    }
  }

  SpaceOrder precedences() {
    std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
    for (std::size_t c = 0; c < chunks_.size(); ++c) {
      const Chunk& ch = chunks_[c];
      for (long cx = cell(ch.x0); cx <= cell(ch.x1); ++cx)
        for (long cy = cell(ch.y0); cy <= cell(ch.y1); ++cy) cells[key(cx, cy)].push_back(c);
    }
    // Each pair once: in the cell of their boxes' overlap's lower corner. Cells in key order, for one answer.
    std::vector<std::int64_t> keys;
    keys.reserve(cells.size());
    for (const auto& [k, list] : cells) keys.push_back(k);
    std::sort(keys.begin(), keys.end());
    for (const std::int64_t k : keys) {
      const auto& list = cells[k];
      for (std::size_t i = 0; i < list.size(); ++i)
        for (std::size_t j = i + 1; j < list.size(); ++j) {
          const Chunk& a = chunks_[list[i]];
          const Chunk& b = chunks_[list[j]];
          if (a.robot == b.robot) continue;
          if (a.x1 < b.x0 || b.x1 < a.x0 || a.y1 < b.y0 || b.y1 < a.y0) continue;
          if (key(cell(std::max(a.x0, b.x0)), cell(std::max(a.y0, b.y0))) != k) continue;
          compare(a, b);
          compare(b, a);
        }
    }
    return order();
  }

 private:
  void chunk(int robot) {
    const auto& runs = runs_[robot];
    const double g = movers_[robot].radius + 0.5 * h_ * movers_[robot].point_speed;
    std::size_t first = 0;
    while (first < runs.size()) {
      double x0 = runs[first].pose.x, x1 = x0, y0 = runs[first].pose.y, y1 = y0;
      std::size_t last = first + 1;
      for (; last < runs.size() && last - first < kChunkRuns; ++last) {
        const auto& p = runs[last].pose;
        const double nx0 = std::min(x0, p.x), nx1 = std::max(x1, p.x), ny0 = std::min(y0, p.y), ny1 = std::max(y1, p.y);
        if (nx1 - nx0 > extent_ || ny1 - ny0 > extent_) break;
        x0 = nx0, x1 = nx1, y0 = ny0, y1 = ny1;
      }
      chunks_.push_back({robot, first, last, x0 - g, y0 - g, x1 + g, y1 + g});
      first = last;
    }
  }

  // For each run of `a`, the latest sample of `b` before the run's first in
  // conflict with it (a's robot waits there for b's), and the earliest.
  void compare(const Chunk& a, const Chunk& b) {
    const auto& ra = runs_[a.robot];
    const auto& rb = runs_[b.robot];
    const auto& ma = movers_[a.robot];
    const auto& mb = movers_[b.robot];
    const double margin = 0.5 * h_ * (ma.point_speed + mb.point_speed);
    for (std::size_t i = a.first; i < a.last; ++i) {
      const long long k = ra[i].lo;
      if (k == 0 || rb[b.first].lo >= k) continue;
      const auto& p = ra[i].pose;
      // Far from all of b's chunk: nothing to test.
      const double reach = ma.radius + 0.5 * h_ * ma.point_speed;
      if (p.x + reach < b.x0 || p.x - reach > b.x1 || p.y + reach < b.y0 || p.y - reach > b.y1) continue;
      auto conflict = [&](std::size_t j) {
        ++stats_.sample_pairs;
        return geometry::footprint_separation(ma.footprint, p, ma.radius, mb.footprint, rb[j].pose, mb.radius,
                                              margin) <= margin;
      };
      for (std::size_t j = b.last; j-- > b.first;) {
        if (rb[j].lo >= k || !conflict(j)) continue;
        if (rb[j].hi >= k) {
          ++stats_.plan_conflicts;  // b stands there while a arrives: the schedule is not clear
          break;
        }
        ++stats_.conflicts;
        std::size_t first = b.first;
        while (first < j && !conflict(first)) ++first;
        found_.push_back({a.robot, k, ra[i].hi, b.robot, rb[first].lo, rb[j].hi});
        break;  // the latest conflict of this run: earlier ones are implied
      }
    }
  }

  SpaceOrder order() {
    std::sort(found_.begin(), found_.end(), [](const Found& x, const Found& y) {
      return std::tie(x.robot, x.after, x.k, x.l) < std::tie(y.robot, y.after, y.k, y.l);
    });
    const long long window = std::max(1LL, std::llround(kMergeSeconds / h_));
    SpaceOrder out;
    auto& meetings = out.meetings;
    auto& stairs = out.precedences;
    for (const Found& f : found_) {
      if (meetings.empty() || meetings.back().robot != f.robot || meetings.back().after != f.after ||
          f.k > meetings.back().kb + window) {
        meetings.push_back({f.robot, f.after, f.k, f.k_last, f.l_first, f.l});
      } else {
        auto& m = meetings.back();
        m.kb = std::max(m.kb, f.k_last);
        m.la = std::min(m.la, f.l_first);
        m.lb = std::max(m.lb, f.l);
      }
      // A robot following another has a step of the staircase at every
      // sample. Waiting at the first of a run of steps for the last one's l
      // is safe and keeps the order (while that l is still before the first
      // k), at the price of waiting up to kMergeSeconds of planned time
      // sooner. Within a meeting only: each meeting's order stands alone.
      const int meeting = static_cast<int>(meetings.size()) - 1;
      const bool same = !stairs.empty() && stairs.back().meeting == meeting;
      if (same && f.l <= stairs.back().l) continue;  // implied by the wait before it
      if (same && (stairs.back().k == f.k || (f.k - stairs.back().k < window && f.l < stairs.back().k)))
        stairs.back().l = f.l;
      else
        stairs.push_back({f.robot, f.k, f.after, f.l, meeting});
    }
    return out;
  }

  long cell(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static std::int64_t key(long cx, long cy) { return (static_cast<std::int64_t>(cx) << 32) ^ (cy & 0xffffffffL); }

  const std::vector<schedule::Mover>& movers_;
  double h_;
  ExecutionGraphStats& stats_;
  double extent_ = 1.0, cell_ = 1.0;
  std::vector<std::vector<Run>> runs_;
  std::vector<Chunk> chunks_;
  std::vector<Found> found_;
};

}  // namespace

bool Meeting::turnable() const { return la > 0 && kb < kForever; }

Precedence Meeting::turned() const { return {after, la, robot, kb, -1}; }

SpaceOrder space_order(const std::vector<schedule::Trajectory>& robots, const std::vector<schedule::Mover>& movers,
                       double h, ExecutionGraphStats& stats) {
  return Finder(robots, movers, h, stats).precedences();
}

}  // namespace itplan::execution::detail
