// Rasters: every cell gets a class (a kind, "obstacle", or none: the default
// terrain), the classes are polygonised by GDAL, and each polygon carries
// its class's kind.
#include "ClassedGrid.hpp"

#include <itplan/core/Numbers.hpp>

#include <gdal_alg.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace itplan::maps::map {
namespace {

// Polygonising a grid costs memory in proportion to its cells.
constexpr double kMaxCells = 16.0 * 1024 * 1024;

std::string value_text(double v) { return core::number_text(v, 15); }

double parse_value(const MapImportOptions& options, const std::string& text) {
  if (const auto v = core::parse_number(text)) return *v;
  throw MapImportError(options.source, "--classes: expected a cell value (a number) before '=', found '" + text + "'");
}

// GDAL's progress callback: FALSE stops polygonising.
int keep_going(double, const char*, void* stop) {
  return static_cast<const core::StopCondition*>(stop)->expired() ? FALSE : TRUE;
}

}  // namespace

Window window_of(const MapImportOptions& options, const std::array<double, 6>& gt, int columns, int rows) {
  Window w{0, 0, columns, rows};
  if (!options.bbox) return w;
  const auto& b = *options.bbox;
  const double x0 = (b[0] - gt[0]) / gt[1], x1 = (b[2] - gt[0]) / gt[1];
  const double y0 = (b[3] - gt[3]) / gt[5], y1 = (b[1] - gt[3]) / gt[5];
  const auto cell = [](double v, int n) {  // NaN and huge values clamp too
    return std::isnan(v) ? 0 : static_cast<int>(std::clamp(v, 0.0, static_cast<double>(n)));
  };
  const int left = cell(std::floor(std::min(x0, x1)), columns);
  const int right = cell(std::ceil(std::max(x0, x1)), columns);
  const int top = cell(std::floor(std::min(y0, y1)), rows);
  const int bottom = cell(std::ceil(std::max(y0, y1)), rows);
  return {left, top, right - left, bottom - top};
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

int class_id(ClassedGrid& grid, const std::string& kind) {
  const auto it = std::find(grid.kinds.begin(), grid.kinds.end(), kind);
  if (it != grid.kinds.end()) return static_cast<int>(it - grid.kinds.begin()) + 1;
  grid.kinds.push_back(kind);
  return static_cast<int>(grid.kinds.size());
}

long long outline_vertices(const ClassedGrid& grid) {
  const int nx = grid.columns, ny = grid.rows;
  // Outside the grid is class 0, as the band's own mask makes unclassed cells.
  const auto at = [&](int x, int y) -> int {
    return x < 0 || y < 0 || x >= nx || y >= ny ? 0 : grid.cells[static_cast<std::size_t>(y) * nx + x];
  };
  long long n = 0;
  for (int y = 0; y <= ny; ++y)
    for (int x = 0; x <= nx; ++x) {
      // The four cells around corner (x, y): a b over c d.
      const int a = at(x - 1, y - 1), b = at(x, y - 1), c = at(x - 1, y), d = at(x, y);
      if (a == b && b == c && c == d) continue;
      // A cell's outline turns here when its two neighbours across the
      // corner's lines are both of its class or both not (and not all three).
      const auto turns = [](int self, int side, int other_side, int diagonal) {
        if (self == 0) return 0;
        const bool s = side == self, o = other_side == self;
        return s == o && !(s && diagonal == self) ? 1 : 0;
      };
      n += turns(a, b, c, d) + turns(b, a, d, c) + turns(c, d, a, b) + turns(d, c, b, a);
    }
  return n;
}

std::array<double, 4> grid_extent(const std::array<double, 6>& gt, int columns, int rows) {
  const double x0 = gt[0], x1 = gt[0] + gt[1] * columns, y0 = gt[3], y1 = gt[3] + gt[5] * rows;
  return {std::min(x0, x1), std::min(y0, y1), std::max(x0, x1), std::max(y0, y1)};
}

SourceData polygonise(const MapImportOptions& options, const ClassedGrid& grid, const char* what) {
  const long long vertices = outline_vertices(grid);
  if (options.simplify <= 0.0 && vertices > kMaxVertices)
    throw MapImportError(options.source, "the map has more than " + std::to_string(kMaxVertices) +
                                             " vertices inside the box (" + std::to_string(vertices) +
                                             " along its classes' outlines), more than a scenario file may hold: "
                                             "give --simplify METRES or a smaller --bbox");
  if (vertices > kMaxPolygonisedVertices)
    throw MapImportError(options.source, "the map has " + std::to_string(vertices) +
                                             " vertices along its classes' outlines inside the box, more than the " +
                                             std::to_string(kMaxPolygonisedVertices) +
                                             " import-map polygonises before simplifying: give a smaller --bbox");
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
  const CPLErr status =
      GDALPolygonize(band, band, layer, 0, nullptr, keep_going, const_cast<core::StopCondition*>(&options.stop));
  options.stop.check();
  if (status != CE_None)
    throw MapImportError(options.source, "cannot polygonise its cells (" + QuietGdal::last_message() + ")");
  SourceData data;
  data.what = what;
  data.extent = grid_extent(transform, grid.columns, grid.rows);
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

SourceData read_raster(GDALDataset& dataset, const MapImportOptions& options) {
  GDALRasterBand* band = dataset.GetRasterBand(1);
  const int columns = dataset.GetRasterXSize(), rows = dataset.GetRasterYSize();
  std::array<double, 6> gt{};
  if (dataset.GetGeoTransform(gt.data()) != CE_None) gt = {0.0, 1.0, 0.0, static_cast<double>(rows), 0.0, -1.0};
  if (gt[2] != 0.0 || gt[4] != 0.0)
    throw MapImportError(options.source, "the raster is rotated (its geotransform has terms 2 and 4); warp it first");
  for (const double v : gt)
    if (!std::isfinite(v))
      throw MapImportError(options.source, "its geotransform holds a value that is not a finite number");
  if (gt[1] == 0.0 || gt[5] == 0.0)
    throw MapImportError(options.source, "its cells have no size (a pixel size of 0 in its geotransform)");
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
  std::map<double, std::string> value_text_of;
  std::map<double, int> id_of;
  for (const auto& [value, kind] : options.classes) {
    const double v = parse_value(options, value);
    if (const auto seen = value_text_of.find(v); seen != value_text_of.end())
      throw MapImportError(options.source, "--classes: the cell value " + value_text(v) + " is given twice ('" +
                                               seen->second + "' and '" + value + "')");
    value_text_of[v] = value;
    id_of[v] = class_id(grid, kind);
  }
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
  data.extent = grid_extent(gt, columns, rows);
  return data;
}

}  // namespace itplan::maps::map
