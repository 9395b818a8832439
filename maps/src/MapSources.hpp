// What import-map reads from its source before reprojection: polygons with a
// kind each, in the source's coordinates, and the source's CRS. A vector
// layer gives its features; a raster is classified and polygonised first.
// Internal to io (GDAL types).
#pragma once

#include <itplan/maps/MapImport.hpp>

#include <gdal_priv.h>
#include <ogr_geometry.h>
#include <ogr_spatialref.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace itplan::maps::map {

// About what the loader's 4 MiB hold: an import stops early on a larger map.
constexpr long kMaxVertices = 400000;
// What polygonising a raster may make before simplification (GDAL's
// features cost about 180 bytes a vertex: some 400 MB).
constexpr long long kMaxPolygonisedVertices = 2'000'000;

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

// The drivers import-map opens sources with: local vector and raster
// formats only (no VRT, WMS, WFS or other driver that reads URLs or other
// files a source names). A null-terminated list for GDALDataset::Open.
const char* const* local_drivers(bool rasters_only);

// Why `path` cannot be read as a local file (a GDAL virtual file such as
// /vsicurl/ or /vsistdin/, a URL, a device, no such file), or nothing.
// Archives (/vsizip/, /vsitar/, /vsigzip/) of a local file are allowed when
// `archives` says so (a source the user names, not a path inside data).
std::optional<std::string> local_file_problem(const std::string& path, bool archives);

SourceData read_vector(GDALDataset& dataset, const MapImportOptions& options);
SourceData read_raster(GDALDataset& dataset, const MapImportOptions& options);
// A ROS map_server YAML (image, resolution, origin, negate, thresholds).
SourceData read_ros_map(const MapImportOptions& options);

}  // namespace itplan::maps::map
