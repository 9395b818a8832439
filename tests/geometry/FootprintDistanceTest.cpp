// Distances between footprints, against hand-computed values and against
// Boost.Geometry as an outside reference.
#include <itplan/geometry/FootprintDistance.hpp>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include <cmath>
#include <numbers>

namespace itplan::geometry {
namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint>;

BgPolygon outline(const Footprint& f, const Pose2& pose) {
  BgPolygon poly;
  for (const auto& p : world_vertices(f, pose)) bg::append(poly.outer(), BgPoint(p.x(), p.y()));
  bg::correct(poly);
  return poly;
}

TEST(FootprintDistance, AlignedBoxesAreAsFarApartAsTheirFaces) {
  const Footprint box = BoxFootprint{2.0, 1.0};
  EXPECT_NEAR(footprint_distance(box, {0, 0, 0}, box, {5, 0, 0}), 3.0, 1e-12);
  EXPECT_NEAR(footprint_distance(box, {0, 0, 0}, box, {0, 4, 0}), 3.0, 1e-12);
  EXPECT_EQ(footprint_distance(box, {0, 0, 0}, box, {1.5, 0.2, 0.3}), 0.0);  // overlapping
  EXPECT_EQ(footprint_distance(box, {0, 0, 0}, box, {2.0, 0, 0}), 0.0);      // touching
}

TEST(FootprintDistance, ACornerFacingAFace) {
  const Footprint square = BoxFootprint{2.0, 2.0};
  // Turned by 45 degrees, the square's corner reaches sqrt(2) towards the other.
  EXPECT_NEAR(footprint_distance(square, {0, 0, std::numbers::pi / 4}, square, {4, 0, 0}), 3.0 - std::sqrt(2.0), 1e-12);
}

TEST(FootprintDistance, CirclesAndPolygons) {
  const Footprint circle = CircleFootprint{0.5};
  const Footprint box = BoxFootprint{2.0, 1.0};
  EXPECT_NEAR(footprint_distance(circle, {0, 0, 0}, circle, {3, 4, 0}), 4.0, 1e-12);
  EXPECT_NEAR(footprint_distance(circle, {3, 0, 0}, box, {0, 0, 0}), 1.5, 1e-12);
  EXPECT_NEAR(footprint_distance(box, {0, 0, 0}, circle, {2, 1.5, 0}), std::hypot(1.0, 1.0) - 0.5, 1e-12);
  EXPECT_EQ(footprint_distance(circle, {0.2, 0.1, 0}, box, {0, 0, 0}), 0.0);  // the centre inside the box
}

TEST(FootprintDistance, ApartMeansFartherThanTheMargin) {
  const Footprint box = BoxFootprint{2.0, 1.0};
  const double r = bounding_radius(box);
  EXPECT_TRUE(footprints_apart(box, {0, 0, 0}, r, box, {2.5, 0, 0}, r, 0.4));
  EXPECT_FALSE(footprints_apart(box, {0, 0, 0}, r, box, {2.5, 0, 0}, r, 0.5));
  EXPECT_TRUE(footprints_apart(box, {0, 0, 0}, r, box, {50, 0, 0}, r, 1.0));
}

RC_GTEST_PROP(FootprintDistanceProperties, AgreesWithBoostGeometry, ()) {
  const auto number = [](int lo, int hi) { return *rc::gen::inRange(lo, hi) / 100.0; };
  const Footprint a = BoxFootprint{number(20, 400), number(20, 300)};
  // A convex pentagon of random size.
  const double s = number(30, 200);
  const Footprint b = PolygonFootprint{{{s, 0}, {0.3 * s, s}, {-s, 0.6 * s}, {-0.8 * s, -0.7 * s}, {0.2 * s, -s}}};
  const Pose2 pa{number(-500, 500), number(-500, 500), number(-314, 314)};
  const Pose2 pb{number(-500, 500), number(-500, 500), number(-314, 314)};
  const double ours = footprint_distance(a, pa, b, pb);
  const double theirs = bg::distance(outline(a, pa), outline(b, pb));
  RC_ASSERT(std::abs(ours - theirs) < 1e-9);
  RC_ASSERT(footprint_distance(b, pb, a, pa) == ours);
}

RC_GTEST_PROP(FootprintDistanceProperties, ApartIsExactlyDistanceBeyondTheMargin, ()) {
  const auto number = [](int lo, int hi) { return *rc::gen::inRange(lo, hi) / 100.0; };
  const Footprint a = BoxFootprint{number(20, 400), number(20, 300)};
  const Footprint b = *rc::gen::element(0, 1) == 0 ? Footprint(BoxFootprint{number(20, 300), number(20, 300)})
                                                   : Footprint(CircleFootprint{number(10, 200)});
  const Pose2 pa{number(-300, 300), number(-300, 300), number(-314, 314)};
  const Pose2 pb{number(-300, 300), number(-300, 300), number(-314, 314)};
  const double margin = number(0, 50);
  RC_ASSERT(footprints_apart(a, pa, bounding_radius(a), b, pb, bounding_radius(b), margin) ==
            (footprint_distance(a, pa, b, pb) > margin));
}

RC_GTEST_PROP(FootprintDistanceProperties, SeparationBoundsTheDistanceAndIsExactWhereItDecides, ()) {
  const auto number = [](int lo, int hi) { return *rc::gen::inRange(lo, hi) / 100.0; };
  const BoxFootprint box_a{number(20, 400), number(20, 300)}, box_b{number(20, 300), number(20, 300)};
  const Pose2 pa{number(-300, 300), number(-300, 300), number(-314, 314)};
  const Pose2 pb{number(-300, 300), number(-300, 300), number(-314, 314)};
  const double margin = number(0, 50);
  const auto as_polygon = [](const BoxFootprint& b) {
    const double l = 0.5 * b.length, w = 0.5 * b.width;
    return Footprint(PolygonFootprint{{{-l, -w}, {l, -w}, {l, w}, {-l, w}}});
  };
  const Footprint a = box_a, b = box_b;
  const double ra = bounding_radius(a), rb = bounding_radius(b);
  const double s = footprint_separation(a, pa, ra, b, pb, rb, margin);
  const double d = footprint_distance(a, pa, b, pb);
  RC_ASSERT(s <= d + 1e-9);
  if (s >= 0.0 && s <= margin) RC_ASSERT(std::abs(s - d) < 1e-9);
  RC_ASSERT((s <= 0.0) == (d == 0.0));
  // The boxes' closed form is the polygons' separating-axis value.
  RC_ASSERT(std::abs(s - footprint_separation(as_polygon(box_a), pa, ra, as_polygon(box_b), pb, rb, margin)) < 1e-9);
}

}  // namespace
}  // namespace itplan::geometry
