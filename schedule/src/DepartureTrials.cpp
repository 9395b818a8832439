// The reservation table's departure trials: for one motion of a robot, the
// reserved segments that can meet it (windows found in closed form), then
// departure times tried one after another, each skipping past the meeting
// that ruled out the one before.
#include <itplan/Error.hpp>
#include <itplan/schedule/Reservations.hpp>

#include "MotionBounds.hpp"

#include <itplan/geometry/FootprintDistance.hpp>
#include <itplan/geometry/Motion.hpp>

#include <algorithm>
#include <cmath>

namespace itplan::schedule {

using namespace motion_bounds;  // NOLINT(google-build-using-namespace): this file's own arithmetic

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

}  // namespace itplan::schedule
