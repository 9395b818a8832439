#include <itplan/Error.hpp>
#include <itplan/schedule/Reservations.hpp>

#include <itplan/geometry/FootprintDistance.hpp>
#include <itplan/geometry/Motion.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace itplan::schedule {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr long long kNever = std::numeric_limits<long long>::max();
// A segment covering more cells than this is kept in a list every query scans.
constexpr long kMaxCellsPerSegment = 4096;
// Departure times tried per edge before giving up on waiting for it to clear.
constexpr int kMaxDepartureTrials = 20000;

geometry::Pose2 pose_on(const geometry::Pose2& a, const geometry::Pose2& b, double t0, double t1, double t) {
  if (!(t1 > t0) || std::isinf(t1)) return a;
  return geometry::interpolate(a, b, std::clamp((t - t0) / (t1 - t0), 0.0, 1.0));
}

// Grid indices k with k h in [t0, t1]; the upper one kNever for an infinite t1.
long long first_grid(double t, double h) { return static_cast<long long>(std::ceil(t / h)); }
long long last_grid(double t, double h) { return std::isinf(t) ? kNever : static_cast<long long>(std::floor(t / h)); }

struct Range {
  long long k0, k1;
};

// The times in [t0, t1] at which a point at p0 at time t0, moving with
// velocity v, is within `reach` of the origin; false for none. Bounding
// circles first: only there do footprints need a closer look.
bool within_reach(double px, double py, double vx, double vy, double t0, double t1, double reach, double& lo,
                  double& hi) {
  const double a = vx * vx + vy * vy, b = 2 * (px * vx + py * vy), c = px * px + py * py - reach * reach;
  if (a == 0.0) {
    lo = t0, hi = t1;
    return c <= 0.0;
  }
  const double disc = b * b - 4 * a * c;
  if (disc < 0.0) return false;
  const double root = std::sqrt(disc);
  lo = std::max(t0, t0 + (-b - root) / (2 * a));
  hi = std::min(t1, t0 + (-b + root) / (2 * a));
  return lo <= hi;
}

// Velocity of the centre along a segment (zero for standing still).
void velocity(const geometry::Pose2& a, const geometry::Pose2& b, double t0, double t1, double& vx, double& vy) {
  const double span = t1 - t0;
  if (!(span > 0.0) || std::isinf(span)) {
    vx = vy = 0.0;
    return;
  }
  vx = (b.x - a.x) / span;
  vy = (b.y - a.y) / span;
}

}  // namespace

double schedule_time_step(const std::vector<Mover>& movers, double resolution) {
  double fastest = 0.0;
  for (const auto& m : movers) fastest = std::max(fastest, m.point_speed);
  return fastest > 0.0 ? resolution / fastest : 1.0;
}

Reservations::Reservations(std::vector<Mover> movers, const std::vector<geometry::Pose2>& starts, double time_step)
    : movers_(std::move(movers)), robots_(movers_.size()), h_(time_step) {
  if (starts.size() != movers_.size()) throw UsageError("Reservations: one start per robot");
  if (!(h_ > 0.0)) throw UsageError("Reservations: the time step must be positive");
  double radius = 0.0, speed = 0.0;
  for (const auto& m : movers_) {
    radius = std::max(radius, m.radius);
    speed = std::max(speed, m.point_speed);
  }
  reach_ = radius + h_ * speed;
  cell_ = std::max(1.0, 2.0 * reach_);
  for (std::size_t r = 0; r < robots_.size(); ++r) reserve(static_cast<int>(r), Trajectory(0.0, starts[r]));
}

void Reservations::reserve(int robot, Trajectory trajectory) {
  if (trajectory.empty()) throw UsageError("Reservations::reserve: empty trajectory");
  robots_[robot].trajectory = std::move(trajectory);
  index(robot);
}

void Reservations::index(int robot) {
  Booking& b = robots_[robot];
  b.segments.clear();
  b.cells.clear();
  b.big.clear();
  const auto& pts = b.trajectory.points();
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    b.segments.push_back({pts[i].t, pts[i + 1].t, pts[i].pose, pts[i + 1].pose, false});
  b.segments.push_back({pts.back().t, kInf, pts.back().pose, pts.back().pose, true});
  const double r = movers_[robot].radius;
  for (std::uint32_t s = 0; s < b.segments.size(); ++s) {
    const Segment& seg = b.segments[s];
    const long cx0 = static_cast<long>(std::floor((std::min(seg.a.x, seg.b.x) - r) / cell_));
    const long cx1 = static_cast<long>(std::floor((std::max(seg.a.x, seg.b.x) + r) / cell_));
    const long cy0 = static_cast<long>(std::floor((std::min(seg.a.y, seg.b.y) - r) / cell_));
    const long cy1 = static_cast<long>(std::floor((std::max(seg.a.y, seg.b.y) + r) / cell_));
    if ((cx1 - cx0 + 1) * (cy1 - cy0 + 1) > kMaxCellsPerSegment) {
      b.big.push_back(s);
      continue;
    }
    for (long cx = cx0; cx <= cx1; ++cx)
      for (long cy = cy0; cy <= cy1; ++cy) b.cells[key(cx, cy)].push_back(s);
  }
}

void Reservations::candidates(int j, const Box& box, double t0, double t1, std::vector<std::uint32_t>& out) const {
  out.clear();
  const Booking& b = robots_[j];
  auto take = [&](const std::vector<std::uint32_t>& ids) {
    for (const auto s : ids) {
      const Segment& seg = b.segments[s];
      if (seg.t1 >= t0 && seg.t0 <= t1) out.push_back(s);
    }
  };
  take(b.big);
  const double grow = reach_;  // the cells already hold j's radius; this covers the viewer's and the margin
  const long cx0 = static_cast<long>(std::floor((box.x0 - grow) / cell_));
  const long cx1 = static_cast<long>(std::floor((box.x1 + grow) / cell_));
  const long cy0 = static_cast<long>(std::floor((box.y0 - grow) / cell_));
  const long cy1 = static_cast<long>(std::floor((box.y1 + grow) / cell_));
  if ((cx1 - cx0 + 1) * (cy1 - cy0 + 1) > kMaxCellsPerSegment) {
    for (std::uint32_t s = 0; s < b.segments.size(); ++s) {
      const Segment& seg = b.segments[s];
      if (seg.t1 >= t0 && seg.t0 <= t1) out.push_back(s);
    }
  } else {
    for (long cx = cx0; cx <= cx1; ++cx)
      for (long cy = cy0; cy <= cy1; ++cy)
        if (const auto it = b.cells.find(key(cx, cy)); it != b.cells.end()) take(it->second);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

bool Reservations::apart(int r, const geometry::Pose2& pr, int j, const geometry::Pose2& pj) const {
  return geometry::footprints_apart(movers_[r].footprint, pr, movers_[r].radius, movers_[j].footprint, pj,
                                    movers_[j].radius, margin(r, j));
}

std::vector<SafeInterval> Reservations::safe_intervals(const Viewer& viewer, const geometry::Pose2& pose) const {
  const int r = viewer.robot;
  std::vector<Range> unsafe;
  std::vector<std::uint32_t> ids;
  const Box box{pose.x, pose.y, pose.x, pose.y};
  for (int j = 0; j < static_cast<int>(robots_.size()); ++j) {
    if (j == r) continue;
    const bool skip_tail = viewer.ignore_tail && (*viewer.ignore_tail)[j];
    candidates(j, box, 0.0, kInf, ids);
    for (const auto s : ids) {
      const Segment& seg = robots_[j].segments[s];
      if (seg.tail && skip_tail) continue;
      const long long k0 = first_grid(seg.t0, h_), k1 = last_grid(seg.t1, h_);
      if (k0 > k1) continue;
      if (seg.tail || seg.a == seg.b) {
        if (!apart(r, pose, j, seg.a)) unsafe.push_back({k0, k1});
        continue;
      }
      double vx, vy, lo, hi;
      velocity(seg.a, seg.b, seg.t0, seg.t1, vx, vy);
      const double reach = movers_[r].radius + movers_[j].radius + margin(r, j);
      if (!within_reach(seg.a.x - pose.x, seg.a.y - pose.y, vx, vy, seg.t0, seg.t1, reach, lo, hi)) continue;
      const long long g0 = std::max(k0, first_grid(lo, h_)), g1 = std::min(k1, last_grid(hi, h_));
      for (long long k = g0; k <= g1; ++k)
        if (!apart(r, pose, j, pose_on(seg.a, seg.b, seg.t0, seg.t1, k * h_))) unsafe.push_back({k, k});
    }
  }
  std::sort(unsafe.begin(), unsafe.end(), [](const Range& a, const Range& b) { return a.k0 < b.k0; });
  std::vector<SafeInterval> safe;
  const double eps = 1e-6 * h_;
  long long covered = -1;  // every grid index up to this one is unsafe or accounted for
  for (const Range& u : unsafe) {
    if (u.k0 > covered + 1) safe.push_back({covered < 0 ? 0.0 : covered * h_ + eps, u.k0 * h_ - eps});
    covered = std::max(covered, u.k1);
    if (covered == kNever) break;
  }
  if (covered != kNever) safe.push_back({covered < 0 ? 0.0 : covered * h_ + eps, kInf});
  return safe;
}

std::optional<double> Reservations::earliest_departure(const Viewer& viewer, const geometry::Pose2& a,
                                                       const geometry::Pose2& b, double duration, double lo,
                                                       double hi) const {
  if (lo > hi) return std::nullopt;
  if (!(duration > 0.0)) return lo;
  const int r = viewer.robot;
  struct Near {
    int j;
    const Segment* seg;
  };
  std::vector<Near> near;
  std::vector<std::uint32_t> ids;
  const Box box{std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
  for (int j = 0; j < static_cast<int>(robots_.size()); ++j) {
    if (j == r) continue;
    const bool skip_tail = viewer.ignore_tail && (*viewer.ignore_tail)[j];
    candidates(j, box, lo, hi + duration, ids);
    for (const auto s : ids) {
      const Segment& seg = robots_[j].segments[s];
      if (seg.tail && skip_tail) continue;
      near.push_back({j, &seg});
    }
  }
  if (near.empty()) return lo;
  double vx, vy;
  velocity(a, b, 0.0, duration, vx, vy);
  double tau = lo;
  for (int trial = 0; trial < kMaxDepartureTrials && tau <= hi; ++trial) {
    // Grid times strictly inside the traversal (its ends are the poses' safe
    // intervals' business), and only where the bounding circles meet.
    double next = tau + h_;
    bool clear = true;
    for (const Near& n : near) {
      const Segment& seg = *n.seg;
      const double t0 = std::max(tau, seg.t0), t1 = std::min(tau + duration, seg.t1);
      if (t0 > t1) continue;
      double ux, uy, from, to;
      velocity(seg.a, seg.b, seg.t0, seg.t1, ux, uy);
      // Relative centre position at t0: ours minus theirs.
      const double px = a.x + vx * (t0 - tau) - (seg.a.x + ux * (t0 - seg.t0));
      const double py = a.y + vy * (t0 - tau) - (seg.a.y + uy * (t0 - seg.t0));
      const double reach = movers_[r].radius + movers_[n.j].radius + margin(r, n.j);
      if (!within_reach(px, py, vx - ux, vy - uy, t0, t1, reach, from, to)) continue;
      const long long k0 = std::max(static_cast<long long>(std::floor(tau / h_)) + 1, first_grid(from, h_));
      const long long k1 = std::min(static_cast<long long>(std::ceil((tau + duration) / h_)) - 1, last_grid(to, h_));
      for (long long k = k0; k <= k1; ++k) {
        const double t = k * h_;
        if (t <= tau || t >= tau + duration) continue;
        const double f = (t - tau) / duration;
        if (apart(r, geometry::interpolate(a, b, f), n.j, pose_on(seg.a, seg.b, seg.t0, seg.t1, t))) continue;
        // Someone standing forever blocks this point of the motion for every later departure.
        if (seg.tail) return std::nullopt;
        clear = false;
        // Someone standing still until t1 blocks it until then.
        if (seg.a == seg.b) next = std::max(next, seg.t1 - f * duration - h_);
        break;
      }
      if (!clear) break;
    }
    if (clear) return tau;
    tau = next;
  }
  return std::nullopt;
}

std::vector<int> Reservations::robots_met(int robot, const Trajectory& trajectory, bool tails_only) const {
  std::vector<std::pair<double, int>> met;
  std::vector<std::uint32_t> ids;
  const auto& pts = trajectory.points();
  std::vector<Segment> own;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    own.push_back({pts[i].t, pts[i + 1].t, pts[i].pose, pts[i + 1].pose, false});
  own.push_back({pts.back().t, kInf, pts.back().pose, pts.back().pose, true});
  for (int j = 0; j < static_cast<int>(robots_.size()); ++j) {
    if (j == robot) continue;
    double first = kInf;
    for (const Segment& mine : own) {
      const Box box{std::min(mine.a.x, mine.b.x), std::min(mine.a.y, mine.b.y), std::max(mine.a.x, mine.b.x),
                    std::max(mine.a.y, mine.b.y)};
      candidates(j, box, mine.t0, mine.t1, ids);
      for (const auto s : ids) {
        const Segment& seg = robots_[j].segments[s];
        if (tails_only && !seg.tail) continue;
        const double t0 = std::max(mine.t0, seg.t0), t1 = std::min(mine.t1, seg.t1);
        const long long k0 = first_grid(t0, h_), k1 = last_grid(t1, h_);
        if (k0 > k1 || k0 * h_ >= first) continue;
        const bool still = (mine.tail || mine.a == mine.b) && (seg.tail || seg.a == seg.b);
        const long long last = still ? k0 : k1;
        for (long long k = k0; k <= last; ++k) {
          const double t = k * h_;
          if (!apart(robot, pose_on(mine.a, mine.b, mine.t0, mine.t1, t), j,
                     pose_on(seg.a, seg.b, seg.t0, seg.t1, t))) {
            first = std::min(first, t);
            break;
          }
        }
      }
    }
    if (first < kInf) met.push_back({first, j});
  }
  std::sort(met.begin(), met.end());
  std::vector<int> out;
  for (const auto& [t, j] : met) out.push_back(j);
  return out;
}

bool Reservations::clear_of(int robot, const geometry::Pose2& pose, int other,
                            const std::vector<geometry::Pose2>& poses) const {
  const double spare = margin(robot, other) + h_ * movers_[other].point_speed;
  for (const auto& p : poses)
    if (!geometry::footprints_apart(movers_[robot].footprint, pose, movers_[robot].radius, movers_[other].footprint, p,
                                    movers_[other].radius, spare))
      return false;
  return true;
}

std::vector<geometry::Pose2> Reservations::route_samples(const Trajectory& trajectory) const {
  const auto& pts = trajectory.points();
  std::vector<geometry::Pose2> out{pts.front().pose};
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (pts[i - 1].pose == pts[i].pose) continue;
    const double span = pts[i].t - pts[i - 1].t;
    const long steps = std::max(1L, static_cast<long>(std::ceil(span / h_)));
    for (long k = 1; k <= steps; ++k)
      out.push_back(geometry::interpolate(pts[i - 1].pose, pts[i].pose, static_cast<double>(k) / steps));
  }
  return out;
}

}  // namespace itplan::schedule
