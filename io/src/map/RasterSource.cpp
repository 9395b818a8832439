// Rasters: every cell gets a class (a kind, "obstacle", or none: the default
// terrain), the classes are polygonised by GDAL, and each polygon carries
// its class's kind. A ROS map's cells are classed free, occupied or unknown
// by map_server's rule before that.
#include "MapSources.hpp"

#include <gdal_alg.h>
#include <ogrsf_frmts.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

namespace itplan::io::map {
namespace {

// Polygonising a grid costs memory in proportion to its cells.
constexpr double kMaxCells = 16.0 * 1024 * 1024;

struct ClassedGrid {
  int columns = 0, rows = 0;
  std::array<double, 6> transform{};  // GDAL's geotransform of the grid
  std::vector<GByte> cells;           // 0: no class; k: kinds[k - 1]
  std::vector<std::string> kinds;
};

struct Window {
  int x = 0, y = 0, columns = 0, rows = 0;
};

// The cells the box covers (the whole raster without one).
Window window_of(const MapImportOptions& options, const std::array<double, 6>& gt, int columns, int rows) {
  Window w{0, 0, columns, rows};
  if (!options.bbox) return w;
  const auto& b = *options.bbox;
  const double x0 = (b[0] - gt[0]) / gt[1], x1 = (b[2] - gt[0]) / gt[1];
  const double y0 = (b[3] - gt[3]) / gt[5], y1 = (b[1] - gt[3]) / gt[5];
  const int left = std::clamp(static_cast<int>(std::floor(std::min(x0, x1))), 0, columns);
  const int right = std::clamp(static_cast<int>(std::ceil(std::max(x0, x1))), 0, columns);
  const int top = std::clamp(static_cast<int>(std::floor(std::min(y0, y1))), 0, rows);
  const int bottom = std::clamp(static_cast<int>(std::ceil(std::max(y0, y1))), 0, rows);
  return {left, top, right - left, bottom - top};
}

std::string value_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.15g", v);
  return buffer;
}

std::vector<double> read_band(const MapImportOptions& options, GDALRasterBand& band, const Window& w) {
  if (static_cast<double>(w.columns) * w.rows > kMaxCells)
    throw MapImportError(options.source, "the raster's box holds " + std::to_string(w.columns) + " x " +
                                             std::to_string(w.rows) + " cells, more than " +
                                             std::to_string(static_cast<long>(kMaxCells)) + "; give a smaller --bbox");
  std::vector<double> values(static_cast<std::size_t>(w.columns) * w.rows);
  if (band.RasterIO(GF_Read, w.x, w.y, w.columns, w.rows, values.data(), w.columns, w.rows, GDT_Float64, 0, 0) !=
      CE_None)
    throw MapImportError(options.source, "its cells cannot be read (" + QuietGdal::last_message() + ")");
  return values;
}

SourceData polygonise(const MapImportOptions& options, const ClassedGrid& grid, const char* what) {
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  GDALDriver* memory = GetGDALDriverManager()->GetDriverByName("Memory");
  GDALDatasetUniquePtr cells(mem->Create("", grid.columns, grid.rows, 1, GDT_Byte, nullptr));
  auto transform = grid.transform;
  cells->SetGeoTransform(transform.data());
  GDALRasterBand* band = cells->GetRasterBand(1);
  if (band->RasterIO(GF_Write, 0, 0, grid.columns, grid.rows, const_cast<GByte*>(grid.cells.data()), grid.columns,
                     grid.rows, GDT_Byte, 0, 0) != CE_None)
    throw MapImportError(options.source, "cannot classify its cells (" + QuietGdal::last_message() + ")");
  GDALDatasetUniquePtr shapes(memory->Create("", 0, 0, 0, GDT_Unknown, nullptr));
  OGRLayer* layer = shapes->CreateLayer("classes", nullptr, wkbPolygon, nullptr);
  OGRFieldDefn field("class", OFTInteger);
  layer->CreateField(&field);
  // The band is its own mask: class 0 (no class) makes no polygon.
  if (GDALPolygonize(band, band, layer, 0, nullptr, nullptr, nullptr) != CE_None)
    throw MapImportError(options.source, "cannot polygonise its cells (" + QuietGdal::last_message() + ")");
  SourceData data;
  data.what = what;
  data.extent = {transform[0], transform[3] + transform[5] * grid.rows, transform[0] + transform[1] * grid.columns,
                 transform[3]};
  layer->ResetReading();
  for (auto& feature : *layer) {
    const int k = feature->GetFieldAsInteger(0);
    if (k < 1 || k > static_cast<int>(grid.kinds.size())) continue;
    SourceFeature f;
    f.id = feature->GetFID();
    f.geometry.reset(feature->StealGeometry());
    f.kind = grid.kinds[static_cast<std::size_t>(k - 1)];
    data.features.push_back(std::move(f));
  }
  return data;
}

// Class ids for the kinds a class table names, 1-based, in first-seen order.
int class_id(ClassedGrid& grid, const std::string& kind) {
  const auto it = std::find(grid.kinds.begin(), grid.kinds.end(), kind);
  if (it != grid.kinds.end()) return static_cast<int>(it - grid.kinds.begin()) + 1;
  grid.kinds.push_back(kind);
  return static_cast<int>(grid.kinds.size());
}

double parse_value(const MapImportOptions& options, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v))
    throw MapImportError(options.source,
                         "--classes: expected a cell value (a number) before '=', found '" + text + "'");
  return v;
}

}  // namespace

SourceData read_raster(GDALDataset& dataset, const MapImportOptions& options) {
  GDALRasterBand* band = dataset.GetRasterBand(1);
  const int columns = dataset.GetRasterXSize(), rows = dataset.GetRasterYSize();
  std::array<double, 6> gt{};
  if (dataset.GetGeoTransform(gt.data()) != CE_None) gt = {0.0, 1.0, 0.0, static_cast<double>(rows), 0.0, -1.0};
  if (gt[2] != 0.0 || gt[4] != 0.0)
    throw MapImportError(options.source, "the raster is rotated (its geotransform has terms 2 and 4); warp it first");
  const Window w = window_of(options, gt, columns, rows);
  if (w.columns == 0 || w.rows == 0) throw MapImportError(options.source, "the box holds none of the raster's cells");
  const std::vector<double> values = read_band(options, *band, w);

  if (options.classes.empty()) {
    std::set<double> seen;
    for (const double v : values) {
      seen.insert(v);
      if (seen.size() > 8) break;
    }
    std::string list;
    for (const double v : seen) list += (list.empty() ? "" : ", ") + value_text(v);
    throw MapImportError(options.source, "raster band 1 has no classes for its values (" + list +
                                             (seen.size() > 8 ? ", ..." : "") +
                                             "): give --classes VALUE=KIND,... (a kind or 'obstacle' each)");
  }
  ClassedGrid grid;
  grid.columns = w.columns;
  grid.rows = w.rows;
  grid.transform = {gt[0] + w.x * gt[1], gt[1], 0.0, gt[3] + w.y * gt[5], 0.0, gt[5]};
  std::map<double, int> id_of;
  for (const auto& [value, kind] : options.classes) id_of[parse_value(options, value)] = class_id(grid, kind);
  grid.cells.resize(values.size());
  bool any = false;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const auto it = id_of.find(values[i]);
    grid.cells[i] = it == id_of.end() ? 0 : static_cast<GByte>(it->second);
    any = any || grid.cells[i] != 0;
  }
  if (!any) throw MapImportError(options.source, "no cell of raster band 1 has a value --classes names");
  SourceData data = polygonise(options, grid, "raster band 1");
  if (const OGRSpatialReference* srs = dataset.GetSpatialRef()) data.srs.reset(srs->Clone());
  data.extent = {gt[0], gt[3] + gt[5] * rows, gt[0] + gt[1] * columns, gt[3]};
  return data;
}

SourceData read_ros_map(const MapImportOptions& options) {
  YAML::Node yaml;
  try {
    yaml = YAML::LoadFile(options.source);
  } catch (const YAML::Exception& e) {
    throw MapImportError(options.source, "not a ROS map YAML: " + e.msg);
  }
  auto need = [&](const char* key) {
    const YAML::Node n = yaml[key];
    if (!n.IsDefined())
      throw MapImportError(options.source, std::string("a ROS map YAML needs '") + key +
                                               "' (image, resolution, origin; negate and thresholds optional)");
    return n;
  };
  std::string image;
  double resolution = 0.0, occupied = 0.65, free = 0.196;
  bool negate = false;
  std::array<double, 2> origin{};
  try {
    image = need("image").as<std::string>();
    resolution = need("resolution").as<double>();
    const YAML::Node o = need("origin");
    origin = {o[0].as<double>(), o[1].as<double>()};
    if (yaml["negate"]) negate = yaml["negate"].as<int>() != 0;
    if (yaml["occupied_thresh"]) occupied = yaml["occupied_thresh"].as<double>();
    if (yaml["free_thresh"]) free = yaml["free_thresh"].as<double>();
  } catch (const YAML::Exception& e) {
    throw MapImportError(options.source, "line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw MapImportError(options.source, "resolution must be a positive number of metres per cell");
  std::filesystem::path image_path(image);
  if (image_path.is_relative()) image_path = std::filesystem::path(options.source).parent_path() / image_path;
  GDALDatasetUniquePtr dataset(
      GDALDataset::Open(image_path.string().c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
  if (!dataset)
    throw MapImportError(options.source,
                         "cannot open its image '" + image_path.string() + "' (" + QuietGdal::last_message() + ")");
  const int columns = dataset->GetRasterXSize(), rows = dataset->GetRasterYSize();
  const std::array<double, 6> gt{origin[0], resolution, 0.0, origin[1] + rows * resolution, 0.0, -resolution};
  const Window w = window_of(options, gt, columns, rows);
  if (w.columns == 0 || w.rows == 0) throw MapImportError(options.source, "the box holds none of the map's cells");
  const std::vector<double> values = read_band(options, *dataset->GetRasterBand(1), w);

  // map_server's trinary rule, then the class table (free, occupied, unknown).
  std::map<std::string, std::string> kind_of{{"free", options.kind}, {"occupied", "obstacle"}, {"unknown", "obstacle"}};
  for (const auto& [name, kind] : options.classes) {
    if (!kind_of.count(name))
      throw MapImportError(options.source,
                           "--classes: a ROS map's classes are free, occupied and unknown, found '" + name + "'");
    kind_of[name] = kind;
  }
  ClassedGrid grid;
  grid.columns = w.columns;
  grid.rows = w.rows;
  grid.transform = {gt[0] + w.x * gt[1], gt[1], 0.0, gt[3] + w.y * gt[5], 0.0, gt[5]};
  const int free_id = class_id(grid, kind_of["free"]);
  const int occupied_id = class_id(grid, kind_of["occupied"]);
  const int unknown_id = class_id(grid, kind_of["unknown"]);
  grid.cells.resize(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double p = negate ? values[i] / 255.0 : (255.0 - values[i]) / 255.0;
    grid.cells[i] = static_cast<GByte>(p > occupied ? occupied_id : p < free ? free_id : unknown_id);
  }
  SourceData data = polygonise(options, grid, "the map's image");
  data.extent = {gt[0], gt[3] + gt[5] * rows, gt[0] + gt[1] * columns, gt[3]};
  return data;
}

}  // namespace itplan::io::map
