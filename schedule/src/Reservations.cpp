#include <itplan/Error.hpp>
#include <itplan/schedule/Reservations.hpp>

#include "MotionBounds.hpp"

#include <itplan/core/Numbers.hpp>
#include <itplan/geometry/FootprintDistance.hpp>
#include <itplan/geometry/Motion.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace itplan::schedule {

using namespace motion_bounds;  // NOLINT(google-build-using-namespace): this file's own arithmetic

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
  first_current_.assign(robots_.size(), 0);
  for (std::size_t r = 0; r < robots_.size(); ++r) reserve(static_cast<int>(r), Trajectory(0.0, starts[r]));
}

bool Reservations::apart(int r, const geometry::Pose2& pr, int j, const geometry::Pose2& pj, double extra) const {
  return geometry::footprints_apart(movers_[r].footprint, pr, movers_[r].radius, movers_[j].footprint, pj,
                                    movers_[j].radius, margin(r, j) + extra);
}

double Reservations::separation(int r, const geometry::Pose2& pr, int j, const geometry::Pose2& pj,
                                double extra) const {
  return geometry::footprint_separation(movers_[r].footprint, pr, movers_[r].radius, movers_[j].footprint, pj,
                                        movers_[j].radius, margin(r, j) + extra);
}

long long Reservations::next_test(long long k, double separation, double margin, double closing_speed) const {
  if (!(separation > margin) || !(closing_speed > 0.0)) return k + 1;
  // Until then the distance, shrinking at most closing_speed, stays above the margin.
  const double steps = std::ceil((separation - margin) / (closing_speed * h_) * (1.0 - 1e-9));
  return k + std::max(1LL, static_cast<long long>(std::min(steps, 1e15)));
}

std::vector<SafeInterval> Reservations::safe_intervals(const ReservationView& viewer,
                                                       const geometry::Pose2& pose) const {
  if (viewer.alone) return {SafeInterval{}};
  const int r = viewer.robot;
  std::vector<Range> unsafe;
  std::vector<Near> near;
  candidates(r, Box{pose.x, pose.y, pose.x, pose.y}, 0.0, kInf, near);
  for (const Near& n : near) {
    const int j = n.robot;
    const Segment& seg = *n.segment;
    if (seg.tail && viewer.ignore_tail && (*viewer.ignore_tail)[j]) continue;
    const long long k0 = first_grid(seg.t0, h_), k1 = last_grid(seg.t1, h_);
    if (k0 > k1) continue;
    if (seg.tail || seg.a == seg.b) {
      if (!apart(r, pose, j, seg.a, seg.slack)) unsafe.push_back({k0, k1});
      continue;
    }
    double vx, vy, lo, hi;
    velocity(seg.a, seg.b, seg.t0, seg.t1, vx, vy);
    const double m = margin(r, j) + seg.slack;
    const double reach = movers_[r].radius + movers_[j].radius + m;
    if (!within_reach(seg.a.x - pose.x, seg.a.y - pose.y, vx, vy, seg.t0, seg.t1, reach, lo, hi)) continue;
    const long long g0 = std::max(k0, first_grid(lo, h_)), g1 = std::min(k1, last_grid(hi, h_));
    const double closing =
        closing_speed(0.0, 0.0, 0.0, 0.0, vx, vy, turn_rate(seg.a, seg.b, seg.t0, seg.t1), movers_[j].radius);
    for (long long k = g0; k <= g1;) {
      const double d = separation(r, pose, j, pose_on(seg.a, seg.b, seg.t0, seg.t1, k * h_), seg.slack);
      if (!(d > m)) unsafe.push_back({k, k});
      k = next_test(k, d, m, closing);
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

std::optional<double> Reservations::earliest_departure(const ReservationView& viewer, const geometry::Pose2& a,
                                                       const geometry::Pose2& b, double duration, double lo,
                                                       double hi) const {
  if (lo > hi) return std::nullopt;
  if (!(duration > 0.0) || viewer.alone) return lo;
  std::vector<Near> near;
  seen_near(viewer, Box{std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)}, lo,
            hi + duration, near);
  return departure_among(viewer.robot, a, b, duration, lo, hi, near);
}

void Reservations::seen_near(const ReservationView& viewer, const Box& box, double t0, double t1,
                             std::vector<Near>& out) const {
  candidates(viewer.robot, box, t0, t1, out);
  if (viewer.ignore_tail)
    std::erase_if(out, [&](const Near& n) { return n.segment->tail && (*viewer.ignore_tail)[n.robot]; });
}

std::vector<Reservations::QueryStep> Reservations::query_steps(int robot,
                                                               const std::vector<geometry::MotionSample>& steps) const {
  std::vector<QueryStep> out;
  if (steps.empty()) return out;
  const double most = 0.25 * h_ * movers_[robot].point_speed, radius = movers_[robot].radius;
  out.push_back({steps.front().t, steps.front().pose, 0.0});
  for (std::size_t i = 0; i + 1 < steps.size();) {
    const Run run = longest_run(steps, i, kMaxStepsMerged, most, radius);
    out.push_back({steps[run.end].t, steps[run.end].pose, run.slack});
    i = run.end;
  }
  return out;
}

bool Reservations::none_near(const ReservationView& viewer, const geometry::Pose2& a, const geometry::Pose2& b,
                             double length, double t0, double t1) const {
  if (viewer.alone) return true;
  // Covers the box earliest_departure_along looks in: the steps' poses, grown by their slack (at most this).
  const double r = 0.5 * length * (1.0 + 1e-9) + 1e-9 + 0.25 * h_ * movers_[viewer.robot].point_speed;
  const double cx = 0.5 * (a.x + b.x), cy = 0.5 * (a.y + b.y);
  std::vector<Near> near;
  seen_near(viewer, Box{cx - r, cy - r, cx + r, cy + r}, t0, t1, near);
  // The hash's cells are coarse: no one near whose centre keeps out of the
  // disc's reach (then no departure window opens, nor does any step's).
  const Eigen::Vector2d c(cx, cy);
  return std::all_of(near.begin(), near.end(), [&](const Near& n) {
    const Segment& seg = *n.segment;
    const Eigen::Vector2d p(seg.a.x, seg.a.y), d(seg.b.x - seg.a.x, seg.b.y - seg.a.y);
    const double along = d.squaredNorm() > 0.0 ? std::clamp((c - p).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    const double reach =
        r + movers_[viewer.robot].radius + movers_[n.robot].radius + margin(viewer.robot, n.robot) + seg.slack;
    return (p + along * d - c).norm() > reach * (1.0 + 1e-9);
  });
}

std::optional<double> Reservations::earliest_departure_along(const ReservationView& viewer,
                                                             const std::vector<QueryStep>& steps, double lo,
                                                             double hi) const {
  // Each step's earliest clear departure, shifted back to the motion's start,
  // is a lower bound on the motion's: move the start there and check again
  // from the first step until every step is clear at its own time.
  // (A nanosecond of rounding in the shift back is not a later start.)
  if (lo > hi) return std::nullopt;
  if (viewer.alone || steps.size() < 2) return lo;
  // One look-up in the hash for the whole motion; each step then takes the
  // segments near its own box, in the same order (the answers depend on it).
  Box whole{kInf, kInf, -kInf, -kInf};
  double slack = 0.0;
  for (const auto& s : steps) {
    whole.x0 = std::min(whole.x0, s.pose.x), whole.y0 = std::min(whole.y0, s.pose.y);
    whole.x1 = std::max(whole.x1, s.pose.x), whole.y1 = std::max(whole.y1, s.pose.y);
    slack = std::max(slack, s.slack);
  }
  whole = {whole.x0 - slack, whole.y0 - slack, whole.x1 + slack, whole.y1 + slack};
  std::vector<Near> all, near;
  seen_near(viewer, whole, lo, hi + steps.back().t, all);
  double tau = lo;
  int restarts = 0;
  for (std::size_t i = 1; i < steps.size();) {
    if (tau > hi) return std::nullopt;
    const double offset = steps[i - 1].t, duration = steps[i].t - steps[i - 1].t;
    const geometry::Pose2 &a = steps[i - 1].pose, &b = steps[i].pose;
    const double t0 = tau + offset, t1 = hi + offset + duration;
    const double grow = reach_ + movers_[viewer.robot].radius + steps[i].slack;
    near.clear();
    for (const Near& n : all) {
      const Segment& seg = *n.segment;
      const double reach = grow + movers_[n.robot].radius + seg.slack;
      if (seg.t1 < t0 || seg.t0 > t1 || std::max(seg.a.x, seg.b.x) + reach < std::min(a.x, b.x) ||
          std::min(seg.a.x, seg.b.x) - reach > std::max(a.x, b.x) ||
          std::max(seg.a.y, seg.b.y) + reach < std::min(a.y, b.y) ||
          std::min(seg.a.y, seg.b.y) - reach > std::max(a.y, b.y))
        continue;
      near.push_back(n);
    }
    const auto step = duration > 0.0
                          ? departure_among(viewer.robot, a, b, duration, t0, hi + offset, near, steps[i].slack)
                          : std::optional<double>(t0);
    if (!step) return std::nullopt;
    if (const double later = *step - offset; later > tau + 1e-9) {
      if (++restarts > kMaxDepartureTrials) return std::nullopt;
      tau = later;
      i = 1;
      continue;
    }
    ++i;
  }
  return tau <= hi ? std::optional<double>(tau) : std::nullopt;
}

std::vector<int> Reservations::robots_met(int robot, const Trajectory& trajectory, bool tails_only) const {
  std::vector<double> first(robots_.size(), kInf);
  std::vector<Near> near;
  std::vector<Segment> own;
  std::uint32_t unindexed = 0;  // ids only matter in the hash
  append_segments(robot, trajectory, 0, unindexed, own);
  for (const Segment& mine : own) {
    const Box box{std::min(mine.a.x, mine.b.x), std::min(mine.a.y, mine.b.y), std::max(mine.a.x, mine.b.x),
                  std::max(mine.a.y, mine.b.y)};
    candidates(robot, box, mine.t0, mine.t1, near);
    double vx, vy;
    velocity(mine.a, mine.b, mine.t0, mine.t1, vx, vy);
    const double turn = turn_rate(mine.a, mine.b, mine.t0, mine.t1);
    for (const Near& n : near) {
      const int j = n.robot;
      const Segment& seg = *n.segment;
      if (tails_only && !seg.tail) continue;
      const double t0 = std::max(mine.t0, seg.t0), t1 = std::min(mine.t1, seg.t1);
      const long long k0 = first_grid(t0, h_), k1 = last_grid(t1, h_);
      if (k0 > k1 || k0 * h_ >= first[j]) continue;
      const bool mine_still = mine.tail || mine.a == mine.b, theirs_still = seg.tail || seg.a == seg.b;
      const long long last = mine_still && theirs_still ? k0 : k1;
      double ux, uy;
      velocity(seg.a, seg.b, seg.t0, seg.t1, ux, uy);
      const double closing = closing_speed(vx, vy, turn, movers_[robot].radius, ux, uy,
                                           turn_rate(seg.a, seg.b, seg.t0, seg.t1), movers_[j].radius);
      const double extra = mine.slack + seg.slack;
      const double m = margin(robot, j) + extra;
      for (long long k = k0; k <= last;) {
        const double t = k * h_;
        const double d = separation(robot, pose_on(mine.a, mine.b, mine.t0, mine.t1, t), j,
                                    pose_on(seg.a, seg.b, seg.t0, seg.t1, t), extra);
        if (!(d > m)) {
          first[j] = std::min(first[j], t);
          break;
        }
        if (!(closing > 0.0)) break;  // both stand: apart now, apart for good
        k = next_test(k, d, m, closing);
      }
    }
  }
  std::vector<std::pair<double, int>> met;
  for (std::size_t j = 0; j < robots_.size(); ++j)
    if (first[j] < kInf) met.push_back({first[j], static_cast<int>(j)});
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
