// The arithmetic the reservation table's checks stand on (schedule/Reservations.hpp):
// poses along a timed segment, the grid of check times, when two moving
// discs come within reach (in closed form), how fast footprints can close
// in, and how far a run of poses strays from one straight motion. Shared by
// the table's spatial hash, its queries and its departure trials.
#pragma once

#include <itplan/core/Numbers.hpp>
#include <itplan/geometry/Motion.hpp>
#include <itplan/geometry/Pose2.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace itplan::schedule::motion_bounds {

using core::kInf;
inline constexpr long long kNever = std::numeric_limits<long long>::max();
// A segment covering more cells than this is kept in a list every query scans.
inline constexpr long kMaxCellsPerSegment = 4096;
// Departure times tried per edge before giving up on waiting for it to clear.
inline constexpr int kMaxDepartureTrials = 20000;
// Steps of a motion a query step may stand for (its strays are checked pairwise).
inline constexpr std::size_t kMaxStepsMerged = 256;
// Points of a reserved trajectory a segment may stand for: fewer, as a
// trajectory extended is merged again this far back.
inline constexpr std::size_t kMaxPointsMerged = 64;
// Stale hash entries tolerated beyond as many as there are live ones.
inline constexpr std::size_t kStaleEntriesKept = 1 << 16;
// The same for entries of segments before the horizon (forget_before).
inline constexpr std::size_t kPastEntriesKept = 1 << 10;

inline geometry::Pose2 pose_on(const geometry::Pose2& a, const geometry::Pose2& b, double t0, double t1, double t) {
  if (!(t1 > t0) || std::isinf(t1)) return a;
  return geometry::interpolate(a, b, std::clamp((t - t0) / (t1 - t0), 0.0, 1.0));
}

// Grid indices k with k h in [t0, t1]; the upper one kNever for an infinite t1.
inline long long first_grid(double t, double h) { return static_cast<long long>(std::ceil(t / h)); }
inline long long last_grid(double t, double h) {
  return std::isinf(t) ? kNever : static_cast<long long>(std::floor(t / h));
}

struct Range {
  long long k0, k1;
};

// The times in [t0, t1] at which a point at p0 at time t0, moving with
// velocity v, is within `reach` of the origin; false for none. Bounding
// circles first: only there do footprints need a closer look.
inline bool within_reach(double px, double py, double vx, double vy, double t0, double t1, double reach, double& lo,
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

struct Span {
  double lo = kInf, hi = -kInf;
  bool empty() const { return lo > hi; }
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
};

// The s in [lo, hi] with |c + d s| <= r: an interval, as the distance is convex in s.
inline Span within_on_segment(const Eigen::Vector2d& c, const Eigen::Vector2d& d, double lo, double hi, double r) {
  const double a = d.squaredNorm(), b = c.dot(d), q = c.squaredNorm() - r * r;
  if (a == 0.0) return q <= 0.0 ? Span{lo, hi} : Span{};
  const double disc = b * b - a * q;
  if (disc < 0.0) return {};
  const double root = std::sqrt(disc);
  const double s0 = std::max(lo, (-b - root) / a), s1 = std::min(hi, (-b + root) / a);
  return s0 <= s1 ? Span{s0, s1} : Span{};
}

// The departures tau at which a robot whose centre goes from a to b in
// `duration` comes within `reach` of a centre going from A at s0 with
// velocity u until s1 (a tail: standing from s0 on). With f = (t - tau) /
// duration, the meetings (f, t) form a convex set (an ellipse cut by a box),
// so the departures, tau = t - duration f, are an interval: its ends lie on
// the box's edges or at the ellipse's extremes, found in closed form.
inline Span meeting_departures(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double duration,
                               const Eigen::Vector2d& A, const Eigen::Vector2d& u, double s0, double s1, double reach) {
  const Eigen::Vector2d c = a - A, alpha = b - a;
  Span out;
  if (std::isinf(s1)) {  // standing from s0 on: a meeting at fraction f needs tau + duration f >= s0
    const Span f = within_on_segment(c, alpha, 0.0, 1.0, reach);
    if (!f.empty()) out = {s0 - duration * f.hi, kInf};
    return out;
  }
  const double span = s1 - s0;  // with t' = t - s0 in [0, span]: p = c + alpha f - u t', tau = s0 + t' - duration f
  const auto edge_t = [&](double f) {
    const Span t = within_on_segment(c + alpha * f, -u, 0.0, span, reach);
    if (!t.empty()) out.add(s0 + t.lo - duration * f), out.add(s0 + t.hi - duration * f);
  };
  const auto edge_f = [&](double t) {
    const Span f = within_on_segment(c - u * t, alpha, 0.0, 1.0, reach);
    if (!f.empty()) out.add(s0 + t - duration * f.lo), out.add(s0 + t - duration * f.hi);
  };
  edge_t(0.0), edge_t(1.0), edge_f(0.0), edge_f(span);
  Eigen::Matrix2d m;
  m.col(0) = alpha, m.col(1) = -u;
  const double det = m.determinant();
  if (std::abs(det) > 1e-12 * (alpha.squaredNorm() + u.squaredNorm())) {
    const Eigen::Vector2d g = m.transpose().inverse() * Eigen::Vector2d(-duration, 1.0);
    for (const double side : {-1.0, 1.0}) {
      const Eigen::Vector2d z = m.inverse() * (side * reach * g.normalized() - c);
      if (z.x() >= 0.0 && z.x() <= 1.0 && z.y() >= 0.0 && z.y() <= span) out.add(s0 + z.y() - duration * z.x());
    }
  }
  return out;
}

// Velocity of the centre along a segment (zero for standing still).
inline void velocity(const geometry::Pose2& a, const geometry::Pose2& b, double t0, double t1, double& vx, double& vy) {
  const double span = t1 - t0;
  if (!(span > 0.0) || std::isinf(span)) {
    vx = vy = 0.0;
    return;
  }
  vx = (b.x - a.x) / span;
  vy = (b.y - a.y) / span;
}

// How fast a robot moving linearly along a segment (or standing) turns, rad/s.
inline double turn_rate(const geometry::Pose2& a, const geometry::Pose2& b, double t0, double t1) {
  const double span = t1 - t0;
  if (!(span > 0.0) || std::isinf(span)) return 0.0;
  return std::abs(geometry::angle_difference(a.theta, b.theta)) / span;
}

// How fast the distance between two footprints can shrink while each robot
// moves linearly (centre velocity v, turn rate w, bounding radius r): moving
// both by one vector keeps their distance, so only the centres' relative
// velocity counts, plus how fast footprint points turn about their centres.
// Often far below the sum of the point speeds (two boats in file, a robot
// passing one that turns on the spot).
inline double closing_speed(double vx, double vy, double wa, double ra, double ux, double uy, double wb, double rb) {
  const double dx = vx - ux, dy = vy - uy;
  return (std::sqrt(dx * dx + dy * dy) + wa * ra + wb * rb) * (1.0 + 1e-9);
}

// How far any point within `radius` of the centre, driven through the timed
// poses pts[i..j] (straight between them), strays from the one straight
// motion pts[i] -> pts[j] at the same times; between the poses both move
// linearly, so their times are where it is largest. Infinite for a turn of
// more than a quarter, which the bound does not cover.
template <class Timed>
inline double strays(const std::vector<Timed>& pts, std::size_t i, std::size_t j, double radius) {
  const double span = pts[j].t - pts[i].t;
  const double turn = geometry::angle_difference(pts[i].pose.theta, pts[j].pose.theta);
  if (!(span > 0.0) || std::abs(turn) > 0.5 * std::numbers::pi) return kInf;
  double worst = 0.0;
  for (std::size_t k = i + 1; k < j; ++k) {
    const geometry::Pose2 on = geometry::interpolate(pts[i].pose, pts[j].pose, (pts[k].t - pts[i].t) / span);
    const double dx = pts[k].pose.x - on.x, dy = pts[k].pose.y - on.y;
    const double off =
        std::sqrt(dx * dx + dy * dy) + radius * std::abs(geometry::angle_difference(on.theta, pts[k].pose.theta));
    worst = std::max(worst, off);
  }
  return worst;
}

struct Run {
  std::size_t end;
  double slack;
};

// The longest run from pts[i] (at most `most_points` on) that strays no more
// than `most`, found by doubling, then halving the gap to the first run too
// long; only runs that were checked are taken. At least to pts[i + 1].
template <class Timed>
Run longest_run(const std::vector<Timed>& pts, std::size_t i, std::size_t most_points, double most, double radius) {
  const std::size_t last = std::min(pts.size() - 1, i + most_points);
  std::size_t good = i + 1, bad = last + 1;
  double slack = 0.0;
  for (std::size_t gap = 2; good < last && bad == last + 1; gap *= 2) {
    const std::size_t j = std::min(last, i + gap);
    if (const double s = strays(pts, i, j, radius); s <= most)
      good = j, slack = s;
    else
      bad = j;
  }
  while (bad - good > 1) {
    const std::size_t j = good + (bad - good) / 2;
    if (const double s = strays(pts, i, j, radius); s <= most)
      good = j, slack = s;
    else
      bad = j;
  }
  return {good, slack};
}

}  // namespace itplan::schedule::motion_bounds
