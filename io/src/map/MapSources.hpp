// What import-map reads from its source before reprojection: polygons with a
// kind each, in the source's coordinates, and the source's CRS. A vector
// layer gives its features; a raster is classified and polygonised first.
// Internal to io (GDAL types).
#pragma once

#include <itplan/io/MapImport.hpp>

#include <gdal_priv.h>
#include <ogr_geometry.h>
#include <ogr_spatialref.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace itplan::io::map {

struct GeometryDeleter {
  void operator()(OGRGeometry* g) const { OGRGeometryFactory::destroyGeometry(g); }
};
using Geometry = std::unique_ptr<OGRGeometry, GeometryDeleter>;

struct SpatialRefDeleter {
  void operator()(OGRSpatialReference* s) const { s->Release(); }
};
using SpatialRef = std::unique_ptr<OGRSpatialReference, SpatialRefDeleter>;

struct SourceFeature {
  long long id = 0;  // the feature's id in its layer (a raster polygon's index)
  Geometry geometry;
  std::string kind;  // a terrain kind, or "obstacle"
};

struct SourceData {
  std::string what;                     // "layer 'nybb'" or "raster band 1", for messages
  SpatialRef srs;                       // null: the source has no CRS (its coordinates are taken as metres)
  std::array<double, 4> extent{};       // of the whole source, xmin ymin xmax ymax
  std::vector<SourceFeature> features;  // those that meet the box
};

// GDAL's messages collected instead of printed, for the errors we raise.
class QuietGdal {
 public:
  QuietGdal();
  ~QuietGdal();
  QuietGdal(const QuietGdal&) = delete;
  QuietGdal& operator=(const QuietGdal&) = delete;
  static std::string last_message();  // "no reason given" when GDAL said nothing
};

void register_gdal();

SourceData read_vector(GDALDataset& dataset, const MapImportOptions& options);
SourceData read_raster(GDALDataset& dataset, const MapImportOptions& options);
// A ROS map_server YAML (image, resolution, origin, negate, thresholds).
SourceData read_ros_map(const MapImportOptions& options);

}  // namespace itplan::io::map
