#include <itplan/geometry/PolygonCheck.hpp>

#include <gtest/gtest.h>

namespace itplan::test {
namespace {

using geometry::check_polygon;
using geometry::Polygon;

TEST(PolygonCheck, AcceptsSimplePolygonsOfEitherOrientation) {
  const Polygon ccw{{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  const Polygon cw{{0, 0}, {0, 3}, {4, 3}, {4, 0}};
  EXPECT_FALSE(check_polygon(ccw));
  EXPECT_FALSE(check_polygon(cw));
  EXPECT_DOUBLE_EQ(geometry::signed_area(ccw), 12.0);
  EXPECT_DOUBLE_EQ(geometry::signed_area(cw), -12.0);
  EXPECT_FALSE(check_polygon({{0, 0}, {4, 0}, {2, 1}, {4, 3}, {0, 3}}));  // concave is fine for the world
}

TEST(PolygonCheck, RejectsDegeneratePolygons) {
  EXPECT_NE(check_polygon({{0, 0}, {1, 1}})->message.find("at least 3 distinct points, found 2"), std::string::npos);
  EXPECT_NE(check_polygon({{0, 0}, {1, 1}, {0, 0}})->message.find("found 2"), std::string::npos);
  EXPECT_NE(check_polygon({{0, 0}, {1, 0}, {1, 0}, {0, 1}})->message.find("zero length"), std::string::npos);
  EXPECT_NE(check_polygon({{0, 0}, {1, 0}, {2, 0}})->message.find("zero area"), std::string::npos);
}

TEST(PolygonCheck, FindsTheCrossingEdges) {
  const auto bow_tie = check_polygon({{0, 0}, {2, 0}, {0, 2}, {2, 2}});
  ASSERT_TRUE(bow_tie);
  EXPECT_EQ(bow_tie->message, "the polygon is not simple: edge 1-2 meets edge 3-0");
  EXPECT_EQ(bow_tie->point, 3u);
  // A vertex touching another edge is not simple either.
  EXPECT_TRUE(check_polygon({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}));
}

TEST(PolygonCheck, Convexity) {
  EXPECT_TRUE(geometry::is_convex({{0, 0}, {2, 0}, {2, 1}, {0, 1}}));
  EXPECT_TRUE(geometry::is_convex({{0, 0}, {0, 1}, {2, 1}, {2, 0}}));
  EXPECT_FALSE(geometry::is_convex({{0, 0}, {2, 0}, {1, 0.5}, {2, 1}, {0, 1}}));
}

}  // namespace
}  // namespace itplan::test
