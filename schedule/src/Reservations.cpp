#include <itplan/Error.hpp>
#include <itplan/schedule/Reservations.hpp>

#include <itplan/core/Numbers.hpp>
#include <itplan/geometry/FootprintDistance.hpp>
#include <itplan/geometry/Motion.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace itplan::schedule {
namespace {

using core::kInf;
constexpr long long kNever = std::numeric_limits<long long>::max();
// A segment covering more cells than this is kept in a list every query scans.
constexpr long kMaxCellsPerSegment = 4096;
// Departure times tried per edge before giving up on waiting for it to clear.
constexpr int kMaxDepartureTrials = 20000;
// Steps of a motion a query step may stand for (its strays are checked pairwise).
constexpr std::size_t kMaxStepsMerged = 256;
// Points of a reserved trajectory a segment may stand for: fewer, as a
// trajectory extended is merged again this far back.
constexpr std::size_t kMaxPointsMerged = 64;
// Stale hash entries tolerated beyond as many as there are live ones.
constexpr std::size_t kStaleEntriesKept = 1 << 16;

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

struct Span {
  double lo = kInf, hi = -kInf;
  bool empty() const { return lo > hi; }
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
};

// The s in [lo, hi] with |c + d s| <= r: an interval, as the distance is convex in s.
Span within_on_segment(const Eigen::Vector2d& c, const Eigen::Vector2d& d, double lo, double hi, double r) {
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
Span meeting_departures(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double duration, const Eigen::Vector2d& A,
                        const Eigen::Vector2d& u, double s0, double s1, double reach) {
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
void velocity(const geometry::Pose2& a, const geometry::Pose2& b, double t0, double t1, double& vx, double& vy) {
  const double span = t1 - t0;
  if (!(span > 0.0) || std::isinf(span)) {
    vx = vy = 0.0;
    return;
  }
  vx = (b.x - a.x) / span;
  vy = (b.y - a.y) / span;
}

// How fast a robot moving linearly along a segment (or standing) turns, rad/s.
double turn_rate(const geometry::Pose2& a, const geometry::Pose2& b, double t0, double t1) {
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
double closing_speed(double vx, double vy, double wa, double ra, double ux, double uy, double wb, double rb) {
  const double dx = vx - ux, dy = vy - uy;
  return (std::sqrt(dx * dx + dy * dy) + wa * ra + wb * rb) * (1.0 + 1e-9);
}

// How far any point within `radius` of the centre, driven through the timed
// poses pts[i..j] (straight between them), strays from the one straight
// motion pts[i] -> pts[j] at the same times; between the poses both move
// linearly, so their times are where it is largest. Infinite for a turn of
// more than a quarter, which the bound does not cover.
template <class Timed>
double strays(const std::vector<Timed>& pts, std::size_t i, std::size_t j, double radius) {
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
  Booking& b = robots_[robot];
  // Points both trajectories share keep their segments (and hash entries).
  const auto& old = b.trajectory.points();
  const auto& now = trajectory.points();
  std::size_t same = 0;
  while (same < old.size() && same < now.size() && old[same].t == now[same].t && old[same].pose == now[same].pose)
    ++same;
  b.trajectory = std::move(trajectory);
  const bool unchanged = same == old.size() && same == now.size() && !b.segments.empty();
  if (unchanged) return;
  // A segment is kept when every point its run was chosen from is shared,
  // so the segments are those indexing the whole trajectory would give.
  std::size_t keep = 0;
  while (keep < b.segments.size() && !b.segments[keep].tail && b.segments[keep].from + kMaxPointsMerged < same) ++keep;
  index(robot, keep);
}

void Reservations::append_segments(int robot, const Trajectory& trajectory, std::size_t from, std::uint32_t& next_id,
                                   std::vector<Segment>& out) const {
  const auto& pts = trajectory.points();
  // A run of points the robot strays from by at most a quarter of its share
  // of the pair margin is one segment, checked with that much more clearance.
  const double most = 0.25 * h_ * movers_[robot].point_speed, radius = movers_[robot].radius;
  for (std::size_t i = from; i + 1 < pts.size();) {
    const Run run = longest_run(pts, i, kMaxPointsMerged, most, radius);
    out.push_back({pts[i].t, pts[run.end].t, pts[i].pose, pts[run.end].pose, false, next_id++, run.slack,
                   static_cast<std::uint32_t>(i)});
    i = run.end;
  }
  out.push_back({pts.back().t, kInf, pts.back().pose, pts.back().pose, true, next_id++, 0.0,
                 static_cast<std::uint32_t>(pts.size() - 1)});
}

void Reservations::index(int robot, std::size_t keep) {
  Booking& b = robots_[robot];
  const std::size_t from = keep < b.segments.size() ? b.segments[keep].from : 0;
  for (std::size_t s = keep; s < b.segments.size(); ++s) live_entries_ -= b.segments[s].entries;
  b.segments.resize(keep);
  append_segments(robot, b.trajectory, from, next_id_, b.segments);
  for (std::size_t s = keep; s < b.segments.size(); ++s) hash_segment(robot, s);
  // Replaced segments leave stale entries behind: a session replanning all
  // day would scan ever more of them, so the hash is rebuilt once they
  // outnumber the live ones.
  if (entries_ > 2 * live_entries_ + kStaleEntriesKept) rehash();
}

void Reservations::hash_segment(int robot, std::size_t s) {
  Segment& seg = robots_[robot].segments[s];
  const double r = movers_[robot].radius + seg.slack;
  const Entry e{static_cast<std::uint32_t>(robot), static_cast<std::uint32_t>(s), seg.id};
  const long cx0 = static_cast<long>(std::floor((std::min(seg.a.x, seg.b.x) - r) / cell_));
  const long cx1 = static_cast<long>(std::floor((std::max(seg.a.x, seg.b.x) + r) / cell_));
  const long cy0 = static_cast<long>(std::floor((std::min(seg.a.y, seg.b.y) - r) / cell_));
  const long cy1 = static_cast<long>(std::floor((std::max(seg.a.y, seg.b.y) + r) / cell_));
  if ((cx1 - cx0 + 1) * (cy1 - cy0 + 1) > kMaxCellsPerSegment) {
    big_.push_back(e);
    seg.entries = 1;
  } else {
    for (long cx = cx0; cx <= cx1; ++cx)
      for (long cy = cy0; cy <= cy1; ++cy) cells_[key(cx, cy)].push_back(e);
    seg.entries = static_cast<std::uint32_t>((cx1 - cx0 + 1) * (cy1 - cy0 + 1));
  }
  entries_ += seg.entries;
  live_entries_ += seg.entries;
}

void Reservations::rehash() {
  // Queries sort what they find by robot and segment, so the order of
  // entries in a cell, which this changes, changes no answer.
  for (auto& [cell, entries] : cells_) entries.clear();
  big_.clear();
  entries_ = live_entries_ = 0;
  for (std::size_t r = 0; r < robots_.size(); ++r)
    for (std::size_t s = 0; s < robots_[r].segments.size(); ++s) hash_segment(static_cast<int>(r), s);
  std::erase_if(cells_, [](const auto& cell) { return cell.second.empty(); });
}

bool Reservations::live(const Entry& e) const {
  const auto& segments = robots_[e.robot].segments;
  return e.segment < segments.size() && segments[e.segment].id == e.id;
}

void Reservations::candidates(int viewer, const Box& box, double t0, double t1, std::vector<Near>& out) const {
  out.clear();
  auto take = [&](const Entry& e) {
    if (static_cast<int>(e.robot) == viewer || !live(e)) return;
    const Segment& seg = robots_[e.robot].segments[e.segment];
    if (seg.t1 >= t0 && seg.t0 <= t1) out.push_back({static_cast<int>(e.robot), &seg});
  };
  for (const Entry& e : big_) take(e);
  const double grow = reach_;  // the cells already hold each robot's radius; this covers the viewer's and the margin
  const long cx0 = static_cast<long>(std::floor((box.x0 - grow) / cell_));
  const long cx1 = static_cast<long>(std::floor((box.x1 + grow) / cell_));
  const long cy0 = static_cast<long>(std::floor((box.y0 - grow) / cell_));
  const long cy1 = static_cast<long>(std::floor((box.y1 + grow) / cell_));
  if ((cx1 - cx0 + 1) * (cy1 - cy0 + 1) > kMaxCellsPerSegment) {
    for (std::size_t j = 0; j < robots_.size(); ++j)
      for (const Segment& seg : robots_[j].segments)
        if (static_cast<int>(j) != viewer && seg.t1 >= t0 && seg.t0 <= t1) out.push_back({static_cast<int>(j), &seg});
  } else {
    for (long cx = cx0; cx <= cx1; ++cx)
      for (long cy = cy0; cy <= cy1; ++cy)
        if (const auto it = cells_.find(key(cx, cy)); it != cells_.end())
          for (const Entry& e : it->second) take(e);
  }
  // Segments of one robot lie in its vector in time order: sort by robot, then by address.
  std::sort(out.begin(), out.end(), [](const Near& a, const Near& b) {
    return a.robot != b.robot ? a.robot < b.robot : a.segment < b.segment;
  });
  out.erase(std::unique(out.begin(), out.end(), [](const Near& a, const Near& b) { return a.segment == b.segment; }),
            out.end());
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

// departure_among's parts for one motion of robot r: which segments can
// meet it (the windows), and for one departure, the first grid time it
// meets a window's robot.
class Reservations::DepartureTrials {
 public:
  // A segment whose bounding circle can meet the motion, with the departures
  // at which it can, its velocity, and how near the centres come before
  // footprints may meet.
  struct Window {
    const Near* near;
    Span departures;
    double ux, uy, margin, reach;
    double extra;    // clearance over the pair margin: the motion's and the segment's slack
    double closing;  // how fast the footprints can come closer
  };

  DepartureTrials(const Reservations& table, int r, const geometry::Pose2& a, const geometry::Pose2& b, double duration,
                  double extra)
      : t_(table), r_(r), a_(a), b_(b), duration_(duration), extra_(extra) {
    velocity(a, b, 0.0, duration, vx_, vy_);
    turn_ = turn_rate(a, b, 0.0, duration);
    speed_ = closing_speed(vx_, vy_, turn_, t_.movers_[r_].radius, 0.0, 0.0, 0.0, 0.0);
  }

  // Only the segments whose bounding circles can meet the motion for some
  // departure in [lo, hi].
  std::vector<Window> windows(const std::vector<Near>& near, double lo, double hi) const {
    std::vector<Window> out;
    for (const Near& n : near) {
      const Segment& seg = *n.segment;
      double ux, uy;
      velocity(seg.a, seg.b, seg.t0, seg.t1, ux, uy);
      const double extra = extra_ + seg.slack;
      const double m = t_.margin(r_, n.robot) + extra;
      const double reach = t_.movers_[r_].radius + t_.movers_[n.robot].radius + m;
      Span d = meeting_departures({a_.x, a_.y}, {b_.x, b_.y}, duration_, {seg.a.x, seg.a.y}, {ux, uy}, seg.t0, seg.t1,
                                  reach);
      if (d.empty()) continue;
      const double pad = 1e-9 * (1.0 + std::abs(d.lo) + duration_);  // rounding in the closed form
      d.lo -= pad, d.hi += pad;
      if (d.hi < lo || d.lo > hi) continue;
      const double closing = closing_speed(vx_, vy_, turn_, t_.movers_[r_].radius, ux, uy,
                                           turn_rate(seg.a, seg.b, seg.t0, seg.t1), t_.movers_[n.robot].radius);
      out.push_back({&n, d, ux, uy, m, reach, extra, closing});
    }
    return out;
  }

  // A meeting found by a trial: at grid time k h, and how many trials a grid
  // step apart, from this one, are sure to meet the same robot (at least 1).
  struct Meeting {
    long long k = -1;
    long long skip = 1;
  };

  // Whether departing then meets window w's robot at grid time k h (a time
  // strictly inside the traversal).
  std::optional<Meeting> meets_at(const Window& w, double depart, long long k) const {
    const Segment& seg = *w.near->segment;
    const double t = k * t_.h_;
    if (t <= depart || t >= depart + duration_ || t < seg.t0 || t > seg.t1) return std::nullopt;
    const double d = separation_at(w, depart, t);
    if (d > w.margin) return std::nullopt;
    return Meeting{k, trials_still_meeting(w, depart, k, d)};
  }

  // The first grid time at which departing then meets window w's robot.
  std::optional<Meeting> first_meeting(const Window& w, double depart) const {
    const Segment& seg = *w.near->segment;
    const double h = t_.h_;
    const double t0 = std::max(depart, seg.t0), t1 = std::min(depart + duration_, seg.t1);
    if (t0 > t1) return std::nullopt;
    // Relative centre position at t0: ours minus theirs.
    const double px = a_.x + vx_ * (t0 - depart) - (seg.a.x + w.ux * (t0 - seg.t0));
    const double py = a_.y + vy_ * (t0 - depart) - (seg.a.y + w.uy * (t0 - seg.t0));
    const double rx = vx_ - w.ux, ry = vy_ - w.uy;
    double from, to;
    if (!within_reach(px, py, rx, ry, t0, t1, w.reach, from, to)) return std::nullopt;
    const long long k0 = std::max(static_cast<long long>(std::floor(depart / h)) + 1, first_grid(from, h));
    const long long k1 = std::min(static_cast<long long>(std::ceil((depart + duration_) / h)) - 1, last_grid(to, h));
    for (long long k = k0; k <= k1;) {
      const double t = k * h;
      if (t <= depart || t >= depart + duration_) {
        ++k;
        continue;
      }
      const double d = separation_at(w, depart, t);
      if (!(d > w.margin)) {
        Meeting met{k, trials_still_meeting(w, depart, k, d)};
        // They first meet where they just touch, which a later departure soon
        // clears; where the centres come closest they are deepest into each
        // other, and that meeting lasts for more trials.
        const double speed2 = rx * rx + ry * ry;
        const double closest = speed2 > 0.0 ? std::clamp(t0 - (px * rx + py * ry) / speed2, t, to) : t;
        const long long kc = std::clamp(static_cast<long long>(std::llround(closest / h)), k, k1);
        if (kc != k) {
          const double tc = kc * h;
          if (tc > depart && tc < depart + duration_)
            if (const double dc = separation_at(w, depart, tc); !(dc > w.margin))
              met.skip = std::max(met.skip, trials_still_meeting(w, depart, kc, dc));
        }
        return met;
      }
      k = t_.next_test(k, d, w.margin, w.closing);
    }
    return std::nullopt;
  }

 private:
  // Departing i grid steps later moves every point of the robot at a given
  // time by at most i h times the motion's point speed (centre speed plus
  // turn rate times radius), so its distance to the robot
  // met at grid time k (at `separation`) changes by no more than that: the
  // trials before the returned i meet it there again, while k stays inside
  // the traversal. `separation` is the distance or, when they overlap, at
  // least the signed distance (footprint_separation), so no clear departure is skipped.
  long long trials_still_meeting(const Window& w, double depart, long long k, double separation) const {
    const double h = t_.h_;
    if (!(speed_ > 0.0)) return 1;
    const double clears = (w.margin - separation) / (speed_ * h);  // trials until it may clear there
    const double inside = (k * h - depart) / h;                    // trials until time k is its start
    const double steps = std::min(clears, inside) * (1.0 - 1e-9);
    return std::max(1LL, static_cast<long long>(std::ceil(std::min(steps, 1e15))));
  }

  // Departing then, how far apart from window w's robot at grid time t (inside the traversal).
  double separation_at(const Window& w, double depart, double t) const {
    const Segment& seg = *w.near->segment;
    return t_.separation(r_, geometry::interpolate(a_, b_, (t - depart) / duration_), w.near->robot,
                         pose_on(seg.a, seg.b, seg.t0, seg.t1, t), w.extra);
  }

  const Reservations& t_;
  int r_;
  const geometry::Pose2& a_;
  const geometry::Pose2& b_;
  double duration_, extra_;
  double vx_ = 0.0, vy_ = 0.0, turn_ = 0.0;  // the motion's centre velocity and turn rate
  double speed_ = 0.0;                       // and the fastest any point of the robot moves along it
};

std::optional<double> Reservations::departure_among(int r, const geometry::Pose2& a, const geometry::Pose2& b,
                                                    double duration, double lo, double hi,
                                                    const std::vector<Near>& near, double extra) const {
  const DepartureTrials motion(*this, r, a, b, duration, extra);
  const std::vector<DepartureTrials::Window> windows = motion.windows(near, lo, hi);
  if (windows.empty()) return lo;
  // Where the last trial met someone: the next trial, a grid step later,
  // most often meets them there again, so it looks there first.
  const DepartureTrials::Window* met = nullptr;
  DepartureTrials::Meeting meeting;
  double tau = lo;
  for (int trial = 0; trial < kMaxDepartureTrials && tau <= hi; ++trial) {
    const auto open = [&](const DepartureTrials::Window& w) {
      return tau >= w.departures.lo && tau <= w.departures.hi;
    };
    std::optional<DepartureTrials::Meeting> again;
    if (met && open(*met)) again = motion.meets_at(*met, tau, meeting.k);
    if (again) {
      meeting = *again;
    } else {
      met = nullptr;
      for (const auto& w : windows) {
        if (!open(w)) continue;
        if (const auto m = motion.first_meeting(w, tau)) {
          met = &w, meeting = *m;
          break;
        }
      }
    }
    if (!met) return tau;
    const Segment& seg = *met->near->segment;
    // Someone standing forever blocks this point of the motion for every later departure.
    if (seg.tail) return std::nullopt;
    if (seg.a == seg.b) {
      // Someone standing still until t1 blocks it until then.
      const double f = (meeting.k * h_ - tau) / duration;
      tau = std::max(tau + h_, seg.t1 - f * duration - h_);
      continue;
    }
    // Skipped trials are added a step at a time, as stepping through them would.
    for (long long i = meeting.skip; i > 0 && tau <= hi; --i) tau += h_;
  }
  return std::nullopt;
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
