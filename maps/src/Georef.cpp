#include "MapSources.hpp"

#include <itplan/maps/Georef.hpp>

#include <ogr_spatialref.h>

#include <cmath>
#include <memory>

namespace itplan::maps {

std::optional<Frame> frame_from_string(std::string_view name) {
  if (name == "local") return Frame::local;
  if (name == "map") return Frame::map;
  if (name == "wgs84") return Frame::wgs84;
  return std::nullopt;
}

const char* to_string(Frame frame) {
  switch (frame) {
    case Frame::local:
      return "local";
    case Frame::map:
      return "map";
    case Frame::wgs84:
      return "wgs84";
  }
  return "local";
}

namespace {

// Longitude and latitude on WGS 84 and back, in the georef's CRS (x east, y north).
class Projection {
 public:
  explicit Projection(const std::string& crs) {
    map::register_gdal();
    map::QuietGdal quiet;
    if (target_.SetFromUserInput(crs.c_str()) != OGRERR_NONE)
      throw GeorefError("world.georef.crs '" + crs + "' is not a CRS GDAL knows (" + map::QuietGdal::last_message() +
                        ")");
    wgs84_.SetWellKnownGeogCS("WGS84");
    for (auto* srs : {&target_, &wgs84_}) srs->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    to_.reset(OGRCreateCoordinateTransformation(&wgs84_, &target_));
    from_.reset(OGRCreateCoordinateTransformation(&target_, &wgs84_));
    if (!to_ || !from_)
      throw GeorefError("cannot transform between WGS 84 and " + crs + " (" + map::QuietGdal::last_message() + ")");
  }
  geometry::Point2 apply(bool to_map, const geometry::Point2& p) const {
    map::QuietGdal quiet;
    double x = p.x(), y = p.y();
    if (!(to_map ? to_ : from_)->Transform(1, &x, &y) || !std::isfinite(x) || !std::isfinite(y))
      throw GeorefError("the point (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ") has no place in " +
                        (to_map ? "the world's CRS" : "longitude and latitude") + " (" +
                        map::QuietGdal::last_message() + ")");
    return {x, y};
  }

 private:
  OGRSpatialReference target_, wgs84_;
  std::unique_ptr<OGRCoordinateTransformation> to_, from_;
};

}  // namespace

std::vector<geometry::Point2> convert_points(const std::optional<geometry::Georef>& georef, Frame from, Frame to,
                                             const std::vector<geometry::Point2>& points) {
  if (from == to) return points;
  if (!georef) throw GeorefError("the world has no world.georef: its coordinates are its own (import-map writes one)");
  const bool earth = from == Frame::wgs84 || to == Frame::wgs84;
  if (earth && (georef->crs.empty() || georef->crs == "local"))
    throw GeorefError("the world's CRS is local (a source without one): it has no longitude and latitude");
  std::optional<Projection> projection;
  if (earth) projection.emplace(georef->crs);
  std::vector<geometry::Point2> out;
  out.reserve(points.size());
  for (geometry::Point2 p : points) {
    // To the CRS's coordinates first, then on to the frame asked for.
    if (from == Frame::local) p += georef->origin;
    if (from == Frame::wgs84) p = projection->apply(true, p);
    if (to == Frame::local) p -= georef->origin;
    if (to == Frame::wgs84) p = projection->apply(false, p);
    out.push_back(p);
  }
  return out;
}

}  // namespace itplan::maps
