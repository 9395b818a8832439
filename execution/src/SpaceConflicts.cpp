#include "SpaceConflicts.hpp"

#include <itplan/geometry/FootprintDistance.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <tuple>
#include <unordered_map>

namespace itplan::execution::detail {

// Consecutive samples at one pose, k = lo..hi (a robot's last run lasts forever).
struct Run {
  long long lo, hi;
  geometry::Pose2 pose;
  geometry::Heading heading;  // of pose, once for all its comparisons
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

// What the comparisons of one robot's runs with another's found, and what they cost.
struct PairFound {
  std::vector<Found> found;
  ExecutionGraphStats cost;  // its samples not counted (they are the robots')
};

// The order between one robot and one it waits for (meetings numbered from
// 0 within it), and what finding it cost: meetings never span two pairs.
struct PairOrder {
  SpaceOrder order;
  ExecutionGraphStats cost;
};

}  // namespace itplan::execution::detail

namespace itplan::execution {

struct ExecutionGraphCache::State {
  double h = 0.0;
  std::vector<schedule::Trajectory> seen;  // per robot, as last seen (all of it)
  std::vector<std::vector<detail::Run>> runs;
  std::vector<std::vector<detail::Chunk>> chunks;
  std::map<std::uint64_t, detail::PairOrder> pairs;  // by robot, then the robot it waits for
  std::size_t reused = 0;
};

}  // namespace itplan::execution

namespace itplan::execution::detail {
namespace {

constexpr long long kForever = std::numeric_limits<long long>::max() / 4;
// Samples a chunk holds at most: its runs are compared with another chunk's
// all against all. Each run finds one conflict a chunk, and those cost more
// than the tests (most rejected by the bounding circles): 48 built a
// 250-robot graph in 0.39 s, 24 in 0.47 s, 12 in 0.63 s (docs/performance.md).
constexpr std::size_t kChunkRuns = 48;
// How far ahead in planned time one wait may stand in for the staircase's next ones.
constexpr double kMergeSeconds = 0.5;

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
      runs.push_back({k, k, pose, geometry::Heading::of(pose.theta)});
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

// Whether the trajectories are one from `since` on: the pose at it, and the
// points after it up to where the robot stands for good (a session lengthens
// an idle robot's last wait to its clock: the same samples).
bool same_from(const schedule::Trajectory& a, const schedule::Trajectory& b, double since) {
  using It = std::vector<schedule::TimedPose>::const_iterator;
  const auto range = [since](const schedule::Trajectory& t) {
    const auto& p = t.points();
    It first =
        std::upper_bound(p.begin(), p.end(), since, [](double v, const schedule::TimedPose& q) { return v < q.t; });
    It last = p.end() - 1;  // the first point of the last wait
    while (last != p.begin() && (last - 1)->pose == p.back().pose) --last;
    return std::pair{first, std::max(first, last + 1)};
  };
  const auto [fa, la] = range(a);
  const auto [fb, lb] = range(b);
  return a.at(since) == b.at(since) && a.points().back().pose == b.points().back().pose && la - fa == lb - fb &&
         std::equal(fa, la, fb, [](const auto& p, const auto& q) { return p.t == q.t && p.pose == q.pose; });
}

class Finder {
 public:
  // With a cache, the robots whose trajectories are those it saw last keep
  // their samples, and each pair of them what was found between them.
  Finder(const std::vector<schedule::Trajectory>& robots, const std::vector<schedule::Mover>& movers, double h,
         ExecutionGraphStats& stats, ExecutionGraphCache::State* cache)
      : movers_(movers), h_(h), stats_(stats), state_(cache ? *cache : own_) {
    double growth = 0.0;
    for (const auto& m : movers) growth = std::max(growth, m.radius + 0.5 * h * m.point_speed);
    extent_ = std::max(4.0 * growth, 1.0);
    cell_ = extent_ + 2.0 * growth;
    if (state_.h != h || state_.seen.size() != robots.size()) {
      state_ = {};
      state_.h = h;
      state_.seen.resize(robots.size());
      state_.runs.resize(robots.size());
      state_.chunks.resize(robots.size());
    }
    changed_.assign(robots.size(), 1);
    state_.reused = 0;
    std::vector<char> cut(robots.size(), 0);
    std::vector<double> front(robots.size(), 0.0);
    for (std::size_t r = 0; r < robots.size(); ++r) {
      const auto& seen = state_.seen[r];
      const auto& now = robots[r];
      if (!now.points().empty()) front[r] = now.points().front().t;
      // The same from its first point on. One that lost points at its front
      // (a session moves what happened out) keeps what its pairs found, but
      // is sampled again, so that the samples stay as long as what is live.
      if (cache && !state_.runs[r].empty() && !now.points().empty() && seen.points().front().t <= front[r] &&
          same_from(seen, now, front[r])) {
        changed_[r] = 0;
        ++state_.reused;
        cut[r] = seen.points().front().t < front[r];
      }
      if (changed_[r] || cut[r]) {
        if (cache) state_.seen[r] = robots[r];
        state_.runs[r] = runs_of(robots[r], h);
        state_.chunks[r] = chunks_of(static_cast<int>(r));
      }
      stats_.samples += static_cast<long>(state_.runs[r].size());
    }
    std::erase_if(state_.pairs, [&](const auto& entry) {
      const auto [a, b] = robots_of(entry.first);
      return changed_[a] || changed_[b];
    });
    for (auto& [pair, kept] : state_.pairs) {
      const auto [a, b] = robots_of(pair);
      if (cut[a] || cut[b]) drop_before(kept.order, front[a], front[b]);
    }
  }

  SpaceOrder precedences() {
    std::vector<const Chunk*> chunks;
    for (const auto& mine : state_.chunks)
      for (const auto& c : mine) chunks.push_back(&c);
    std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
    for (std::size_t c = 0; c < chunks.size(); ++c) {
      const Chunk& ch = *chunks[c];
      for (long cx = cell(ch.x0); cx <= cell(ch.x1); ++cx)
        for (long cy = cell(ch.y0); cy <= cell(ch.y1); ++cy) cells[key(cx, cy)].push_back(c);
    }
    // The chunks of each robot that changed against those near them; each
    // pair once: in the cell of their boxes' overlap's lower corner, and
    // from the first when both changed. What is found is sorted (order()),
    // so the order of the comparisons does not matter.
    std::unordered_map<std::uint64_t, PairFound> found;  // by robot, then the robot it waits for
    for (std::size_t c = 0; c < chunks.size(); ++c) {
      const Chunk& a = *chunks[c];
      if (!changed_[a.robot]) continue;
      for (long cx = cell(a.x0); cx <= cell(a.x1); ++cx)
        for (long cy = cell(a.y0); cy <= cell(a.y1); ++cy) {
          const std::int64_t k = key(cx, cy);
          for (const std::size_t d : cells[k]) {
            const Chunk& b = *chunks[d];
            if (b.robot == a.robot || (changed_[b.robot] && d < c)) continue;
            if (a.x1 < b.x0 || b.x1 < a.x0 || a.y1 < b.y0 || b.y1 < a.y0) continue;
            if (key(cell(std::max(a.x0, b.x0)), cell(std::max(a.y0, b.y0))) != k) continue;
            compare(a, b, found[pair_key(a.robot, b.robot)]);
            compare(b, a, found[pair_key(b.robot, a.robot)]);
          }
        }
    }
    for (auto& [pair, f] : found) {
      PairOrder& kept = state_.pairs[pair];
      kept = {order(std::move(f.found)), f.cost};
    }
    // Pair after pair, by robot and then the robot it waits for: the order
    // one sort of every conflict gave.
    SpaceOrder out;
    for (const auto& [pair, kept] : state_.pairs) {
      const int offset = static_cast<int>(out.meetings.size());
      out.meetings.insert(out.meetings.end(), kept.order.meetings.begin(), kept.order.meetings.end());
      for (Precedence p : kept.order.precedences) {
        p.meeting += offset;
        out.precedences.push_back(p);
      }
      stats_.sample_pairs += kept.cost.sample_pairs;
      stats_.conflicts += kept.cost.conflicts;
      stats_.plan_conflicts += kept.cost.plan_conflicts;
    }
    if (&state_ == &own_) own_ = {};
    return out;
  }

 private:
  std::vector<Chunk> chunks_of(int robot) const {
    std::vector<Chunk> out;
    const auto& runs = state_.runs[robot];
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
      out.push_back({robot, first, last, x0 - g, y0 - g, x1 + g, y1 + g});
      first = last;
    }
    return out;
  }

  // For each run of `a`, the latest sample of `b` before the run's first in
  // conflict with it (a's robot waits there for b's), and the earliest.
  void compare(const Chunk& a, const Chunk& b, PairFound& out) const {
    const auto& ra = state_.runs[a.robot];
    const auto& rb = state_.runs[b.robot];
    const auto& ma = movers_[a.robot];
    const auto& mb = movers_[b.robot];
    const double margin = 0.5 * h_ * (ma.point_speed + mb.point_speed);
    const double reach2 = (ma.radius + mb.radius + margin) * (ma.radius + mb.radius + margin);
    for (std::size_t i = a.first; i < a.last; ++i) {
      const long long k = ra[i].lo;
      if (k == 0 || rb[b.first].lo >= k) continue;
      const auto& p = ra[i].pose;
      // Far from all of b's chunk: nothing to test.
      const double reach = ma.radius + 0.5 * h_ * ma.point_speed;
      if (p.x + reach < b.x0 || p.x - reach > b.x1 || p.y + reach < b.y0 || p.y - reach > b.y1) continue;
      auto conflict = [&](std::size_t j) {
        ++out.cost.sample_pairs;
        // The bounding circles' test first, as footprint_separation's own, without the call.
        const double dx = p.x - rb[j].pose.x, dy = p.y - rb[j].pose.y;
        if (dx * dx + dy * dy > reach2) return false;
        return geometry::footprint_separation(ma.footprint, p, ra[i].heading, ma.radius, mb.footprint, rb[j].pose,
                                              rb[j].heading, mb.radius, margin) <= margin;
      };
      for (std::size_t j = b.last; j-- > b.first;) {
        if (rb[j].lo >= k || !conflict(j)) continue;
        if (rb[j].hi >= k) {
          ++out.cost.plan_conflicts;  // b stands there while a arrives: the schedule is not clear
          break;
        }
        ++out.cost.conflicts;
        std::size_t first = b.first;
        while (first < j && !conflict(first)) ++first;
        out.found.push_back({a.robot, k, ra[i].hi, b.robot, rb[first].lo, rb[j].hi});
        break;  // the latest conflict of this run: earlier ones are implied
      }
    }
  }

  SpaceOrder order(std::vector<Found> found) const {
    // Every field, so that the order (and so the graph) does not depend on
    // the order the pairs were compared in.
    std::sort(found.begin(), found.end(), [](const Found& x, const Found& y) {
      return std::tie(x.robot, x.after, x.k, x.l, x.k_last, x.l_first) <
             std::tie(y.robot, y.after, y.k, y.l, y.k_last, y.l_first);
    });
    const long long window = std::max(1LL, std::llround(kMergeSeconds / h_));
    SpaceOrder out;
    auto& meetings = out.meetings;
    auto& stairs = out.precedences;
    for (const Found& f : found) {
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

  // A kept pair's meetings that lie before the robots' fronts, now moved
  // out: the robot's samples all half a step before its first point, or
  // the awaited robot's all before its own. Their waits were in what has
  // happened, before any fault a session executes, and so are kept by the
  // plan's times alone (a fresh graph drops most of them too: what a
  // trajectory stands at before its first point is there from the start).
  // The others stay as the samples the pair was compared on found them;
  // from the fronts on those are the samples of now.
  void drop_before(SpaceOrder& order, double front, double front_after) const {
    std::vector<int> index(order.meetings.size(), -1);
    std::vector<Meeting> meetings;
    for (std::size_t m = 0; m < order.meetings.size(); ++m) {
      const Meeting& x = order.meetings[m];
      if ((static_cast<double>(x.kb) + 0.5) * h_ <= front || (static_cast<double>(x.lb) + 0.5) * h_ < front_after)
        continue;
      index[m] = static_cast<int>(meetings.size());
      meetings.push_back(x);
    }
    if (meetings.size() == order.meetings.size()) return;
    std::erase_if(order.precedences, [&](Precedence& p) {
      p.meeting = index[static_cast<std::size_t>(p.meeting)];
      return p.meeting < 0;
    });
    order.meetings = std::move(meetings);
  }

  long cell(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static std::int64_t key(long cx, long cy) { return (static_cast<std::int64_t>(cx) << 32) ^ (cy & 0xffffffffL); }
  std::uint64_t pair_key(int robot, int after) const {
    return static_cast<std::uint64_t>(robot) * static_cast<std::uint64_t>(changed_.size()) +
           static_cast<std::uint64_t>(after);
  }
  std::pair<std::size_t, std::size_t> robots_of(std::uint64_t pair) const {
    const auto n = static_cast<std::uint64_t>(changed_.size());
    return {static_cast<std::size_t>(pair / n), static_cast<std::size_t>(pair % n)};
  }

  const std::vector<schedule::Mover>& movers_;
  double h_;
  ExecutionGraphStats& stats_;
  ExecutionGraphCache::State own_;  // without a cache
  ExecutionGraphCache::State& state_;
  double extent_ = 1.0, cell_ = 1.0;
  std::vector<char> changed_;  // by robot: its samples are new, its pairs compared again
};

}  // namespace

bool Meeting::turnable() const { return la > 0 && kb < kForever; }

Precedence Meeting::turned() const { return {after, la, robot, kb, -1}; }

SpaceOrder space_order(const std::vector<schedule::Trajectory>& robots, const std::vector<schedule::Mover>& movers,
                       double h, ExecutionGraphStats& stats, ExecutionGraphCache::State* cache) {
  return Finder(robots, movers, h, stats, cache).precedences();
}

}  // namespace itplan::execution::detail

namespace itplan::execution {

ExecutionGraphCache::ExecutionGraphCache() : state_(std::make_unique<State>()) {}
ExecutionGraphCache::~ExecutionGraphCache() = default;
ExecutionGraphCache::ExecutionGraphCache(ExecutionGraphCache&&) noexcept = default;
ExecutionGraphCache& ExecutionGraphCache::operator=(ExecutionGraphCache&&) noexcept = default;
std::size_t ExecutionGraphCache::reused() const { return state_->reused; }

}  // namespace itplan::execution
