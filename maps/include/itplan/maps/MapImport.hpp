// `itplan import-map` (docs/formats.md section 6): a world from a GIS vector
// file or a raster (GeoTIFF, PNG/PGM, a ROS map_server YAML), read with GDAL,
// reprojected to metres, clipped, simplified and repaired. GDAL stays in
// io/src/map/; this header shows none of it.
#pragma once

#include <itplan/Error.hpp>
#include <itplan/core/StopCondition.hpp>
#include <itplan/geometry/World.hpp>

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace itplan::maps {

// A source that cannot be imported: names the file, and the layer and
// feature where there is one. what() is "SOURCE: error: MESSAGE", or
// "SOURCE:LINE:COLUMN: error: MESSAGE" for a place in a text file (a ROS map YAML).
class MapImportError : public itplan::InputError {
 public:
  MapImportError(const std::string& source, const std::string& message)
      : itplan::InputError(source + ": error: " + message), message_(message) {}
  MapImportError(const std::string& source, int line, int column, const std::string& message)
      : itplan::InputError(source + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + message),
        message_(message),
        line_(line),
        column_(column) {}
  const std::string& message() const { return message_; }
  int line() const { return line_; }      // 0: no place in a text
  int column() const { return column_; }  // 0: no place in a text

 private:
  std::string message_;
  int line_ = 0, column_ = 0;
};

// The import's stop condition ended it (its time limit, or a cancel from
// another thread): what() says during which step.
class MapImportStopped : public itplan::Error {
 public:
  MapImportStopped(core::StopReason why, const std::string& message) : itplan::Error(message), reason(why) {}
  core::StopReason reason;
};

struct MapImportOptions {
  std::string source;                         // a path GDAL opens (also /vsizip/...), or a ROS map YAML
  std::string layer;                          // vector layer; empty: the first layer that holds polygons
  std::optional<std::array<double, 4>> bbox;  // xmin ymin xmax ymax in the source's coordinates
  std::string crs;                            // "EPSG:N", metric; empty: UTM of the box's centre
  double simplify = 0.0;                      // metres; 0 keeps every vertex
  std::string kind = "land";                  // kind of every polygon, unless kind_field names one
  std::string kind_field;                     // attribute whose value is the polygon's kind
  std::string default_terrain = "water";      // kind of the rest of the box
  // Raster cell value -> kind or "obstacle"; cells of other values are the default terrain.
  // A ROS map's classes are named free, occupied and unknown.
  std::vector<std::pair<std::string, std::string>> classes;
  std::string name;  // the world's name; empty: the source's file stem
  // The world's coordinates are the CRS's own (a ROS map's frame) rather than
  // shifted to start at (0, 0); they must then lie within the loader's ±10^6 m.
  bool keep_origin = false;
  // Checked between features and inside GEOS's repair, clipping and
  // simplification and GDAL's polygonising: MapImportStopped when it fires.
  core::StopCondition stop;
};

struct MapImportReport {
  long features = 0;         // vector features (or raster polygons) read inside the box
  long polygons = 0;         // terrain regions and obstacles written
  long vertices = 0;         // their points, holes included
  long repaired = 0;         // invalid geometries repaired by make-valid
  long slivers = 0;          // polygons and holes smaller than the simplification, dropped
  long split_obstacles = 0;  // obstacles with holes, cut into pieces without (obstacles have none)
  std::string source_crs;    // as GDAL names it; empty when the source has none
  std::vector<std::string> warnings;
};

struct ImportedMap {
  std::string name;
  geometry::World world;  // bounds from (0, 0) (or the CRS's own: keep_origin); world.georef says where that is
  MapImportReport report;
};

// Throws MapImportError for a source, layer, box, CRS or class table it
// cannot use, and for a world the scenario loader would refuse (larger than
// 10^6 m, a polygon of more points than it takes); MapImportStopped when
// options.stop fires. Reads only local files: data never names a URL or a
// GDAL virtual file (a ROS map's image is a plain file beside its YAML).
ImportedMap import_map(const MapImportOptions& options);

// The scenario file import-map writes: version, name and the world, with a
// comment that says where it came from and which sections remain to be written.
// Throws MapImportError when it would exceed the loader's kMaxScenarioBytes.
std::string imported_map_yaml(const ImportedMap& map, const std::string& source);

// "VALUE=KIND,VALUE=KIND" as --classes takes it; throws itplan::InputError.
std::vector<std::pair<std::string, std::string>> parse_classes(const std::string& text);

// Why `kind` cannot name a terrain kind (or obstacle) of an imported map,
// or nothing: empty, or holding '=', ',' or a control character.
std::optional<std::string> kind_problem(const std::string& kind);

}  // namespace itplan::maps
