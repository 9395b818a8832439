// Points between a georeferenced world's frames (world.georef): `local`,
// the world's own metres; `map`, the coordinates of its CRS (local plus the
// origin: a ROS map's frame, a UTM zone's eastings and northings); `wgs84`,
// longitude and latitude in degrees. So that robots and tasks can be placed
// from coordinates read off a map or a GPS, and plans put back on it.
#pragma once

#include <itplan/Error.hpp>
#include <itplan/geometry/World.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace itplan::maps {

enum class Frame { local, map, wgs84 };
std::optional<Frame> frame_from_string(std::string_view name);
const char* to_string(Frame frame);

// A conversion the world's georef cannot make: a world without one (only
// local then), a "local" CRS to or from wgs84, a point outside the CRS's area.
class GeorefError : public Error {
 public:
  using Error::Error;
};

// Each point converted; headings are not (a world's x axis points east
// only approximately: UTM grid north differs from true north by the
// meridian convergence, up to about 3 degrees at a zone's edges).
std::vector<geometry::Point2> convert_points(const std::optional<geometry::Georef>& georef, Frame from, Frame to,
                                             const std::vector<geometry::Point2>& points);

}  // namespace itplan::maps
