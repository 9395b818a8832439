// The reservation table: when a pose is free, when a motion may start, whom a
// trajectory meets.
#include <itplan/geometry/FootprintDistance.hpp>
#include <itplan/schedule/Reservations.hpp>

#include <itplan/geometry/Motion.hpp>
#include <itplan/schedule/Sipp.hpp>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace itplan::schedule {
namespace {

// A generated number in tenths: lo / 10 to (hi - 1) / 10.
double tenths(int lo, int hi) { return *rc::gen::inRange(lo, hi) / 10.0; }

// Two round robots of radius 0.5 driving at 1 m/s (and 1 rad/s): robot 0
// passes along y = 0 from x = 0 to x = 10 in t = 0..10.
struct TwoRobots {
  std::vector<Mover> movers{{geometry::CircleFootprint{0.5}, 0.5, 1.5}, {geometry::CircleFootprint{0.5}, 0.5, 1.5}};
  Reservations table{movers, {{0, 0, 0}, {5, -5, 0}}, schedule_time_step(movers, 0.1)};
  TwoRobots() {
    Trajectory pass(0.0, {0, 0, 0});
    pass.append(10.0, {10, 0, 0});
    table.reserve(0, pass);
  }
  double margin() const { return table.time_step() * 1.5; }  // (1.5 + 1.5) h / 2
};

TEST(Reservations, APoseIsUnsafeWhileSomeoneDrivesThrough) {
  TwoRobots w;
  const auto safe = w.table.safe_intervals({1}, {5, 0, 0});
  ASSERT_EQ(safe.size(), 2u);
  const double h = w.table.time_step();
  // The centres are closer than 1 m + margin between t = 4 - margin and 6 +
  // margin; the intervals end at the first grid time inside that.
  EXPECT_EQ(safe[0].lo, 0.0);
  EXPECT_NEAR(safe[0].hi, 4.0 - w.margin(), h);
  EXPECT_NEAR(safe[1].lo, 6.0 + w.margin(), h);
  EXPECT_TRUE(std::isinf(safe[1].hi));
  // At their ends the robots really are apart.
  EXPECT_GT(5.0 - safe[0].hi, 1.0);
  EXPECT_GT(safe[1].lo - 5.0, 1.0);
  // Far from the road the pose is always free.
  const auto far = w.table.safe_intervals({1}, {5, 3, 0});
  ASSERT_EQ(far.size(), 1u);
  EXPECT_TRUE(std::isinf(far[0].hi));
}

TEST(Reservations, ARobotStandingForeverMakesItsPoseUnsafeForever) {
  TwoRobots w;
  const auto safe = w.table.safe_intervals({1}, {10, 0.5, 0});  // robot 0 ends at (10, 0) and stays
  ASSERT_EQ(safe.size(), 1u);
  // Robot 0 comes within 1 m + margin of the pose at x = 10 - sqrt(1.1^2 - 0.5^2).
  EXPECT_NEAR(safe[0].hi, 10.0 - std::sqrt(1.1 * 1.1 - 0.25), w.table.time_step());
  // Unless it is asked to give way: then only its drive counts.
  const std::vector<char> ignore{1, 0};
  const auto soft = w.table.safe_intervals({1, &ignore}, {10, 0.5, 0});
  ASSERT_EQ(soft.size(), 2u);
  EXPECT_TRUE(std::isinf(soft[1].hi));
}

TEST(Reservations, ACrossingWaitsUntilTheRoadIsClear) {
  TwoRobots w;
  // Robot 1 crosses the road at x = 5 from y = -5 to y = 5 in 10 s: leaving at
  // 0 it would meet robot 0 at (5, 0) at t = 5.
  const geometry::Pose2 a{5, -5, 0}, b{5, 5, 0};
  const auto tau = w.table.earliest_departure({1}, a, b, 10.0, 0.0, 100.0);
  ASSERT_TRUE(tau.has_value());
  EXPECT_GT(*tau, 0.5);
  // The found crossing keeps the robots apart at every millisecond.
  const geometry::Footprint circle = geometry::CircleFootprint{0.5};
  for (double t = *tau; t <= *tau + 10.0; t += 0.001) {
    const double s = (t - *tau) / 10.0;
    const geometry::Pose2 p{5, -5 + 10 * s, 0};
    const geometry::Pose2 q{std::min(t, 10.0), 0, 0};
    ASSERT_GT(geometry::footprint_distance(circle, p, circle, q), 0.0) << "t = " << t;
  }
  // A window that closes before the road is clear has no departure.
  EXPECT_FALSE(w.table.earliest_departure({1}, a, b, 10.0, 0.0, 0.2).has_value());
}

TEST(Reservations, ATrajectoryMeetsTheRobotsStandingInItsWay) {
  TwoRobots w;
  Trajectory through(0.0, {5, -5, 0});
  through.append(20.0, {5, 5, 0});  // reaches the road at t = 10, when robot 0 has parked at (10, 0)
  EXPECT_TRUE(w.table.robots_met(1, through, true).empty());
  Trajectory to_the_end(0.0, {5, -5, 0});
  to_the_end.append(20.0, {10, 0.2, 0});  // drives into robot 0 standing at its end
  EXPECT_EQ(w.table.robots_met(1, to_the_end, true), std::vector<int>{0});
  Trajectory early(0.0, {0, 0.5, 0});
  early.append(1.0, {0, 0.6, 0});  // next to robot 0 while it is still driving
  EXPECT_TRUE(w.table.robots_met(1, early, true).empty());
  EXPECT_EQ(w.table.robots_met(1, early, false), std::vector<int>{0});
}

// Robot 0 to plan among robots 1 to 3 of the same footprint, which keep
// moving (no waits; a robot standing still is waited out by a jump, not step
// by step) between random points of [0, extent]^2 from t = 0, as the
// schedule's trajectories do, and then drive off far away.
struct Crowd {
  geometry::Footprint footprint;
  double radius;
  std::vector<Mover> movers;
  Reservations table;
  std::vector<Trajectory> others;

  // With `cars`, robots 1 to 3 wait a while before each leg and drive its
  // curve, a pose every 0.1 m, as a car's reserved trajectory is.
  Crowd(const geometry::Footprint& shape, double point_speed, double extent, const geometry::AgentType* cars = nullptr)
      : footprint(shape),
        radius(geometry::bounding_radius(shape)),
        movers(4, Mover{shape, radius, point_speed}),
        table(movers, starts(), schedule_time_step(movers, 0.1)) {
    const int most = static_cast<int>(10 * extent);
    for (int j = 1; j < 4; ++j) {
      geometry::Pose2 at{tenths(0, most), tenths(0, most), tenths(-31, 31)};
      Trajectory t(0.0, at);
      for (int leg = 0; leg < 3; ++leg) {
        const geometry::Pose2 next{at.x + tenths(10, 100) * (leg == 1 ? -1 : 1), tenths(0, most), tenths(-31, 31)};
        if (cars) {
          t.append(t.end_time() + tenths(0, 50), at);
          const double start = t.end_time();
          const auto steps = geometry::motion_samples(*cars, at, next, 0.1);
          for (std::size_t k = 1; k < steps.size(); ++k) t.append(start + steps[k].t, steps[k].pose);
        } else {
          t.append(t.end_time() + tenths(5, 20) + std::hypot(next.x - at.x, next.y - at.y) / 1.5 + 3.2, next);
        }
        at = next;
      }
      t.append(t.end_time() + 1000.0, starts()[j]);
      table.reserve(j, t);
      others.push_back(t);
    }
  }
  static std::vector<geometry::Pose2> starts() {
    std::vector<geometry::Pose2> out;
    for (int j = 0; j < 4; ++j) out.push_back({1000.0 + 20 * j, 1000.0, 0.0});
    return out;
  }
  // Whether robot 0, departing at tau and at `mine(t)` t seconds later, is
  // clear of every other robot at every grid time of its motion: a plain
  // check, footprint against footprint, with the pair margin.
  template <class Pose>
  bool clear(double tau, double duration, Pose mine) const {
    const double h = table.time_step();
    for (long long k = static_cast<long long>(std::floor(tau / h)) + 1; k * h < tau + duration; ++k) {
      if (k * h <= tau) continue;
      const geometry::Pose2 at = mine(k * h - tau);
      for (int j = 1; j < 4; ++j)
        if (!geometry::footprints_apart(footprint, at, radius, footprint, others[j - 1].at(k * h), radius,
                                        h * movers[0].point_speed))
          return false;
    }
    return true;
  }
};

// The earliest departure against robots that keep moving (no waits; they end
// far away): the spatial hash, the closed-form departure windows, the skipped
// grid times, the trials skipped after a meeting (by how deep they meet) and
// the look where they last met change nothing: it is the first departure a
// grid step apart from `lo` that a plain check of every robot at every grid
// time clears. For boxes, circles and a polygon (each footprint kind's
// separation has its own lower bound when they overlap).
RC_GTEST_PROP(ReservationsProperties, EarliestDepartureIsTheFirstClearGridTrial, ()) {
  const std::vector<geometry::Footprint> shapes{
      geometry::BoxFootprint{2.0, 1.0}, geometry::CircleFootprint{0.8},
      geometry::PolygonFootprint{{{-1.0, -0.6}, {1.2, -0.4}, {1.4, 0.3}, {-0.8, 0.7}}}};
  const geometry::Footprint shape = *rc::gen::elementOf(shapes);
  // A crowded square as well, where most departures meet someone and wait.
  const int extent = *rc::gen::element(200, 30);
  const Crowd crowd(shape, 1.5 + geometry::bounding_radius(shape), extent);
  const Reservations& table = crowd.table;
  const geometry::Pose2 a{tenths(0, 10 * extent), tenths(0, 10 * extent), 0.0},
      b{tenths(0, 10 * extent), tenths(0, 10 * extent), 0.5};
  const double duration = std::max(0.5, std::hypot(b.x - a.x, b.y - a.y) / 1.5 + 0.5);
  const double lo = tenths(0, 100), hi = lo + 40.0;
  const double h = table.time_step();
  const auto clear = [&](double tau) {
    return crowd.clear(tau, duration, [&](double t) { return geometry::interpolate(a, b, t / duration); });
  };
  std::optional<double> plain;
  for (double tau = lo; tau <= hi; tau += h)
    if (clear(tau)) {
      plain = tau;
      break;
    }
  const std::optional<double> ours = table.earliest_departure({0}, a, b, duration, lo, hi);
  RC_ASSERT(ours.has_value() == plain.has_value());
  if (ours) RC_ASSERT(std::abs(*ours - *plain) < 1e-9);
  RC_TAG(ours && *ours > lo ? "waits" : "leaves at once");
}

// A Reeds-Shepp truck: 2 m x 1 m, 1.5 m/s, 1 rad/s, turning radius `radius`.
geometry::AgentType car(double radius) {
  geometry::AgentType t{"truck", {"land"}, geometry::BoxFootprint{2.0, 1.0}, 1.5, 1.0};
  t.kinematics = {geometry::MotionModel::reeds_shepp, radius};
  return t;
}

// A car turning no tighter than 1.5 to 6 m among three others of its kind
// over `extent` metres (Crowd, driving their curves). Not copied: the crowd
// refers to the car.
struct CarCrowd {
  geometry::AgentType truck = car(tenths(15, 60));
  Crowd crowd;
  explicit CarCrowd(double extent)
      : crowd(truck.footprint, truck.speed + truck.angular_speed * geometry::bounding_radius(truck.footprint), extent,
              &truck) {}
  CarCrowd(const CarCrowd&) = delete;
  CarCrowd& operator=(const CarCrowd&) = delete;
};

// Where a motion of straight steps is at time t (from its start).
geometry::Pose2 along(const std::vector<geometry::MotionSample>& steps, double t) {
  std::size_t k = 1;
  while (k + 1 < steps.size() && steps[k].t < t) ++k;
  const double span = steps[k].t - steps[k - 1].t;
  return geometry::interpolate(steps[k - 1].pose, steps[k].pose,
                               span > 0.0 ? std::clamp((t - steps[k - 1].t) / span, 0.0, 1.0) : 1.0);
}

TEST(ReservationsQuerySteps, ALineIsOneStepAndAnArcFewStepsThatStayNearIt) {
  TwoRobots w;
  const geometry::AgentType truck = car(3.0);
  const auto line = geometry::motion_samples(truck, {0, 0, 0}, {10, 0, 0}, 0.1);
  ASSERT_GT(line.size(), 90u);
  const auto one = w.table.query_steps(0, line);
  ASSERT_EQ(one.size(), 2u);
  EXPECT_EQ(one[1].pose, line.back().pose);
  EXPECT_NEAR(one[1].slack, 0.0, 1e-12);
  // A U-turn on the radius: 9.4 m of arc, about 95 steps of 0.1 m.
  const auto turn = geometry::motion_samples(truck, {0, 0, 0}, {0, 6, std::numbers::pi}, 0.1);
  const auto few = w.table.query_steps(0, turn);
  EXPECT_LT(few.size(), turn.size() / 4);
  EXPECT_GT(few.size(), 2u);
  const double most = 0.25 * w.table.time_step() * 1.5;  // a quarter of robot 0's share of the margin
  for (const auto& s : few) EXPECT_LE(s.slack, most);
}

// Query steps stand for the motion driven: every sample of the curve is
// within its query step's slack (any footprint point), the steps are a
// subset of the samples in order, and a departure found along them is clear
// when the robot drives every sample, checked at every grid time against
// every other robot as the first property does.
RC_GTEST_PROP(ReservationsProperties, DeparturesAlongACurveAreClearForTheCurveDriven, ()) {
  const geometry::AgentType truck = car(tenths(15, 80));
  const double radius = geometry::bounding_radius(truck.footprint);
  const Crowd crowd(truck.footprint, truck.speed + truck.angular_speed * radius, 300.0);
  const Reservations& table = crowd.table;
  const geometry::Pose2 a{tenths(0, 300), tenths(0, 300), tenths(-31, 31)};
  const geometry::Pose2 b{tenths(0, 300), tenths(0, 300), tenths(-31, 31)};
  const auto steps = geometry::motion_samples(truck, a, b, 0.1);
  const auto checked = table.query_steps(0, steps);
  const double h = table.time_step();
  RC_ASSERT(checked.front().t == 0.0 && checked.front().pose == a);
  RC_ASSERT(checked.back().t == steps.back().t && checked.back().pose == steps.back().pose);
  std::size_t q = 1;
  for (const auto& s : steps) {
    while (checked[q].t < s.t) ++q;
    const double span = checked[q].t - checked[q - 1].t;
    const double f = span > 0.0 ? (s.t - checked[q - 1].t) / span : 1.0;
    const geometry::Pose2 on = geometry::interpolate(checked[q - 1].pose, checked[q].pose, f);
    const double strays = std::hypot(s.pose.x - on.x, s.pose.y - on.y) +
                          radius * std::abs(geometry::angle_difference(on.theta, s.pose.theta));
    RC_ASSERT(strays <= checked[q].slack + 1e-9);
    RC_ASSERT(checked[q].slack <= 0.25 * h * crowd.movers[0].point_speed + 1e-12);
  }
  const double lo = tenths(0, 100), hi = lo + 60.0;
  const auto tau = table.earliest_departure_along({0}, checked, lo, hi);
  if (!tau) {
    RC_TAG("no departure");
    return;
  }
  RC_ASSERT(*tau >= lo && *tau <= hi);
  RC_ASSERT(crowd.clear(*tau, steps.back().t, [&](double t) { return along(steps, t); }));
  RC_TAG(*tau > lo ? "waits" : "leaves at once");
}

// A car's reserved curve is checked as a few segments, each a run of its
// poses no footprint point strays from by more than a quarter of the
// robot's share of the pair margin (a line as one).
TEST(Reservations, ACarsReservedCurveIsCheckedAsFewSegments) {
  TwoRobots w;
  const geometry::AgentType truck = car(3.0);
  const auto as_trajectory = [](const std::vector<geometry::MotionSample>& steps) {
    Trajectory t(0.0, steps.front().pose);
    for (std::size_t k = 1; k < steps.size(); ++k) t.append(steps[k].t, steps[k].pose);
    return t;
  };
  const auto line = geometry::motion_samples(truck, {0, 0, 0}, {10, 0, 0}, 0.1);
  w.table.reserve(0, as_trajectory(line));
  // 100 steps of the line, in runs of at most 64, and the standing tail.
  EXPECT_EQ(w.table.segment_count(0), 3u);
  const auto turn = geometry::motion_samples(truck, {0, 0, 0}, {0, 6, std::numbers::pi}, 0.1);
  w.table.reserve(0, as_trajectory(turn));
  EXPECT_GT(w.table.segment_count(0), 3u);
  EXPECT_LT(w.table.segment_count(0), turn.size() / 4);
  // Still unsafe where the arc passes, and safe where it does not.
  const geometry::Pose2 on_arc = turn[turn.size() / 2].pose;
  const auto unsafe = w.table.safe_intervals({1}, {on_arc.x, on_arc.y, 0.0});
  ASSERT_EQ(unsafe.size(), 2u);
  EXPECT_LT(unsafe[0].hi, turn[turn.size() / 2].t);
  EXPECT_GT(unsafe[1].lo, turn[turn.size() / 2].t);
  EXPECT_EQ(w.table.safe_intervals({1}, {-8.0, 3.0, 0.0}).size(), 1u);
}

// Among cars whose reservations are checked as merged segments, a departure
// found is clear of the curves they drive (every pose, every grid time), and
// so is standing at a pose in each safe interval found.
RC_GTEST_PROP(ReservationsProperties, DeparturesAmongCarsAreClearOfTheCurvesTheyDrive, ()) {
  const CarCrowd cars(30.0);
  const Crowd& crowd = cars.crowd;
  const Reservations& table = crowd.table;
  const geometry::Pose2 a{tenths(0, 300), tenths(0, 300), 0.0}, b{tenths(0, 300), tenths(0, 300), 0.5};
  const double duration = std::max(0.5, std::hypot(b.x - a.x, b.y - a.y) / 1.5 + 0.5);
  const double lo = tenths(0, 300), hi = lo + 80.0;
  const auto ours = table.earliest_departure({0}, a, b, duration, lo, hi);
  if (ours)
    RC_ASSERT(crowd.clear(*ours, duration, [&](double t) { return geometry::interpolate(a, b, t / duration); }));
  const double h = table.time_step();
  for (const SafeInterval& in : table.safe_intervals({0}, a))
    for (double t = std::ceil(in.lo / h) * h; t <= std::min(in.hi, 300.0); t += h)
      RC_ASSERT(crowd.clear(t - 0.5 * h, h, [&](double) { return a; }));
  RC_TAG(!ours ? "no departure" : *ours > lo ? "waits" : "leaves at once");
}

// A reservation extended (or cut back, as a restored snapshot is) is checked
// as the same segments as one reserved whole: its answers do not depend on
// the order the schedule built it in.
RC_GTEST_PROP(ReservationsProperties, AReservationExtendedIsCheckedAsIfReservedWhole, ()) {
  const CarCrowd cars(30.0);
  const Crowd& crowd = cars.crowd;
  Reservations grown = crowd.table, whole = crowd.table;
  const Trajectory& full = crowd.others[0];  // robot 1's
  const auto& pts = full.points();
  const auto prefix = [&](std::size_t n) {
    Trajectory t(pts[0].t, pts[0].pose);
    for (std::size_t k = 1; k < n; ++k) t.append(pts[k].t, pts[k].pose);
    return t;
  };
  grown.reserve(1, prefix(pts.size()));
  for (int cut = 0; cut < 3; ++cut) grown.reserve(1, prefix(*rc::gen::inRange<std::size_t>(1, pts.size() + 1)));
  grown.reserve(1, full);
  whole.reserve(1, prefix(1));
  whole.reserve(1, full);
  RC_ASSERT(grown.segment_count(1) == whole.segment_count(1));
  for (int probe = 0; probe < 5; ++probe) {
    const geometry::Pose2 p{tenths(0, 300), tenths(0, 300), tenths(-31, 31)};
    const auto x = grown.safe_intervals({0}, p), y = whole.safe_intervals({0}, p);
    RC_ASSERT(x.size() == y.size());
    for (std::size_t i = 0; i < x.size(); ++i) RC_ASSERT(x[i].lo == y[i].lo && x[i].hi == y[i].hi);
  }
}

// No one near a car's motion (by the disc its curve keeps to) means the
// search over its steps would leave at once: the shortcut gives its answer.
RC_GTEST_PROP(ReservationsProperties, NoOneNearACurveMeansItLeavesAtOnce, ()) {
  const CarCrowd cars(60.0);
  const geometry::AgentType& truck = cars.truck;
  const Crowd& crowd = cars.crowd;
  const Reservations& table = crowd.table;
  const geometry::Pose2 a{tenths(0, 600), tenths(0, 600), tenths(-31, 31)};
  const geometry::Pose2 b{a.x + tenths(-80, 80), a.y + tenths(-80, 80), tenths(-31, 31)};
  const auto steps = geometry::motion_samples(truck, a, b, 0.1);
  const double duration = geometry::motion_duration(truck, a, b);
  const double lo = tenths(0, 1500), hi = lo + tenths(0, 300);
  if (!table.none_near({0}, a, b, duration * truck.speed, lo, hi + duration * (1.0 + 1e-9) + 1e-9)) {
    RC_TAG("someone near");
    return;
  }
  const auto tau = table.earliest_departure_along({0}, table.query_steps(0, steps), lo, hi);
  RC_ASSERT(tau.has_value());
  RC_ASSERT(*tau == lo);
  RC_TAG("no one near");
}

// A session forgets its past (forget_before at its clock): the table then
// answers every question about times from the horizon on as the table that
// remembers everything does, for cars' curves and straight motions alike,
// and for trajectories reserved again after the cut (extended, as the
// scheduler's legs are). Before it, a pose is at least as free.
RC_GTEST_PROP(ReservationsProperties, ForgettingThePastChangesNoAnswerAboutTheFuture, ()) {
  const CarCrowd cars(30.0);
  const Crowd& crowd = cars.crowd;
  Reservations forgetful = crowd.table;
  const double horizon = tenths(0, 600);
  forgetful.forget_before(horizon);
  RC_ASSERT(forgetful.horizon() == horizon);
  RC_ASSERT(forgetful.live_hash_entries() <= crowd.table.live_hash_entries());
  RC_TAG(forgetful.live_hash_entries() < crowd.table.live_hash_entries() ? "forgot some" : "forgot none");
  Reservations whole = crowd.table;
  if (*rc::gen::arbitrary<bool>()) {
    // Robot 1 waits and drives on after the cut; both tables learn it.
    Trajectory more = crowd.others[0];
    more.append(more.end_time() + 5.0, {15.0, 15.0, 0.0});
    forgetful.reserve(1, more);
    whole.reserve(1, more);
  }
  const double h = crowd.table.time_step();
  for (int probe = 0; probe < 5; ++probe) {
    const geometry::Pose2 p{tenths(0, 300), tenths(0, 300), tenths(-31, 31)};
    // Safe intervals cut at the horizon's grid time.
    const double from = std::ceil(horizon / h) * h;
    const auto cut = [&](const std::vector<SafeInterval>& all) {
      std::vector<SafeInterval> out;
      for (SafeInterval i : all)
        if (i.hi >= from) out.push_back({std::max(i.lo, from), i.hi});
      return out;
    };
    const auto x = cut(forgetful.safe_intervals({0}, p)), y = cut(whole.safe_intervals({0}, p));
    RC_ASSERT(x.size() == y.size());
    for (std::size_t i = 0; i < x.size(); ++i) RC_ASSERT(x[i].lo == y[i].lo && x[i].hi == y[i].hi);
    const geometry::Pose2 q{p.x + tenths(-50, 50), p.y + tenths(-50, 50), p.theta};
    const double lo = horizon + tenths(0, 300);
    const double duration = std::hypot(q.x - p.x, q.y - p.y) / 1.5 + 0.5;
    RC_ASSERT(forgetful.earliest_departure({0}, p, q, duration, lo, lo + 60.0) ==
              whole.earliest_departure({0}, p, q, duration, lo, lo + 60.0));
  }
}

// A session replans all day: each arrival reserves trajectories again. The
// entries their old segments leave in the hash are dropped once they
// outnumber the live ones, and the answers stay those of a table that only
// ever held the last trajectories.
TEST(Reservations, TrajectoriesReservedAgainAndAgainLeaveABoundedHash) {
  TwoRobots w;
  const auto zigzag = [](double shift) {
    Trajectory t(0.0, {0, 0, 0});
    for (int k = 1; k <= 200; ++k) t.append(k + shift, {0.5 * k, k % 2 == 0 ? 0.0 : 3.0, 0.0});
    return t;
  };
  std::size_t most = 0;
  for (int round = 0; round < 600; ++round) {
    w.table.reserve(0, zigzag(round % 2 == 0 ? 0.0 : 0.25));
    most = std::max(most, w.table.hash_entries());
  }
  const std::size_t live = w.table.live_hash_entries();
  EXPECT_GT(live, 1000u);
  // 600 rounds kept whole would be 600 times the live entries.
  EXPECT_LE(most, 2 * live + (1u << 16) + live);
  Reservations fresh{w.movers, {{0, 0, 0}, {5, -5, 0}}, w.table.time_step()};
  fresh.reserve(0, zigzag(0.25));
  EXPECT_EQ(fresh.live_hash_entries(), live);
  for (int x = 0; x <= 100; x += 5)
    for (const double y : {0.0, 1.5, 3.0}) {
      const auto ours = w.table.safe_intervals({1}, {double(x), y, 0.0});
      const auto theirs = fresh.safe_intervals({1}, {double(x), y, 0.0});
      ASSERT_EQ(ours.size(), theirs.size());
      for (std::size_t i = 0; i < ours.size(); ++i) {
        EXPECT_EQ(ours[i].lo, theirs[i].lo);
        EXPECT_EQ(ours[i].hi, theirs[i].hi);
      }
    }
  const auto ours = w.table.earliest_departure({1}, {50, -2, 0}, {50, 5, 0}, 7.0, 95.0, 300.0);
  const auto theirs = fresh.earliest_departure({1}, {50, -2, 0}, {50, 5, 0}, 7.0, 95.0, 300.0);
  ASSERT_TRUE(theirs.has_value());
  EXPECT_GT(*theirs, 95.0);
  EXPECT_EQ(ours, theirs);
}

TEST(CurveCache, KeepsEachCurvesQueryStepsOnceAndAnswersAsTheTableDoes) {
  TwoRobots w;
  const geometry::AgentType truck = car(3.0);
  CurveCache cache;
  const geometry::Pose2 a{0, 0, 0}, b{4, 5, 2.0};
  const auto& first = cache.checked(w.table, 0, truck, a, b, 7, 9, 0.1);
  const auto& again = cache.checked(w.table, 0, truck, a, b, 7, 9, 0.1);
  EXPECT_EQ(&first, &again);
  const auto direct = w.table.query_steps(0, geometry::motion_samples(truck, a, b, 0.1));
  ASSERT_EQ(first.size(), direct.size());
  for (std::size_t k = 0; k < direct.size(); ++k) {
    EXPECT_EQ(first[k].pose, direct[k].pose);
    EXPECT_EQ(first[k].slack, direct[k].slack);
  }
  // The way back is another curve.
  EXPECT_NE(&cache.checked(w.table, 0, truck, b, a, 9, 7, 0.1), &first);
}

}  // namespace
}  // namespace itplan::schedule
