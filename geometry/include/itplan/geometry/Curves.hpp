// Shortest paths of a car with a minimum turning radius between two poses:
// Dubins curves (forward only; Dubins 1957, in the closed forms of Shkel and
// Lumelsky 2001) and Reeds-Shepp curves (forward and reverse; Reeds and Shepp
// 1990, with the formulas their paper and its standard implementations use).
// A curve is at most five pieces, each an arc of the turning radius to the
// left or right or a straight line, driven forward or in reverse.
// Written here rather than taken from OMPL so that the library's public link
// line stays free of OMPL; tests/geometry/CurvesOmplTest.cpp compares both.
#pragma once

#include <itplan/geometry/Pose2.hpp>

#include <array>

namespace itplan::geometry {

enum class Steer : std::int8_t { left = 1, straight = 0, right = -1 };

struct CurvePiece {
  Steer steer = Steer::straight;
  double length = 0.0;  // metres along the piece; negative when driven in reverse
};

class Curve {
 public:
  Curve() = default;
  Curve(const Pose2& from, double radius) : from_(from), radius_(radius) {}
  void add(Steer steer, double length);

  const Pose2& from() const { return from_; }
  double radius() const { return radius_; }
  int size() const { return count_; }
  const CurvePiece& piece(int i) const { return pieces_[static_cast<std::size_t>(i)]; }
  // Metres driven, forward and reverse added.
  double length() const;
  // The pose `s` metres along the curve, s in [0, length()].
  Pose2 at(double s) const;
  // The pose at the end of the last piece.
  Pose2 end() const { return at(length()); }

 private:
  Pose2 from_{};
  double radius_ = 1.0;
  std::array<CurvePiece, 5> pieces_{};
  int count_ = 0;
};

// The pose reached from `p` by driving `length` metres (negative: in
// reverse) steering as given with the radius.
Pose2 drive(const Pose2& p, Steer steer, double length, double radius);

// The shortest forward-only curve from `from` to `to` with turns of radius `radius` > 0.
Curve dubins_curve(const Pose2& from, const Pose2& to, double radius);
// The shortest curve with forward and reverse from `from` to `to`.
Curve reeds_shepp_curve(const Pose2& from, const Pose2& to, double radius);

}  // namespace itplan::geometry
