// A ROS map_server YAML and its image: every key checked and located (line,
// column) as the scenario loader does, the image a plain local file beside
// it, then the cells classed free, occupied or unknown by map_server's rule
// for its `mode` (trinary, scale or raw).
#include "ClassedGrid.hpp"

#include <itplan/core/Numbers.hpp>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <map>

namespace itplan::maps::map {
namespace {

// map_server's own coordinates are metres; below a millimetre a cell would
// vanish in the millimetres the world is written in.
constexpr double kMinResolution = 1e-3;

class RosYaml {
 public:
  explicit RosYaml(const std::string& source) : source_(source) {
    try {
      root_ = YAML::LoadFile(source);
    } catch (const YAML::ParserException& e) {
      fail(e.mark, "not a ROS map YAML: " + e.msg);
    } catch (const YAML::Exception& e) {
      throw MapImportError(source, "cannot read it as a ROS map YAML: " + e.msg);
    }
    if (!root_.IsMap()) fail(root_.Mark(), "expected a ROS map YAML: a mapping with image, resolution and origin");
  }

  YAML::Node need(const char* key) const {
    const YAML::Node n = root_[key];
    if (!n.IsDefined())
      fail(root_.Mark(), std::string("a ROS map YAML needs '") + key +
                             "' (image, resolution, origin; negate and thresholds optional)");
    return n;
  }
  YAML::Node optional(const char* key) const { return root_[key]; }

  std::string text(const YAML::Node& n, const std::string& key, const char* expected) const {
    if (!n.IsScalar()) fail(n.Mark(), "'" + key + "': expected " + expected);
    return n.Scalar();
  }

  double number(const YAML::Node& n, const std::string& key, const char* expected) const {
    const std::string t = text(n, key, expected);
    const auto v = core::parse_number(t);
    if (!v) fail(n.Mark(), "'" + key + "': expected " + expected + ", found '" + t + "'");
    return *v;
  }

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    if (mark.line < 0) throw MapImportError(source_, message);
    throw MapImportError(source_, mark.line + 1, mark.column + 1, message);
  }

 private:
  std::string source_;
  YAML::Node root_;
};

// How a cell's value becomes its occupancy (map_server's `mode`).
enum class Mode { trinary, scale, raw };

struct RosMap {
  std::filesystem::path image;
  double resolution = 0.0, occupied = 0.65, free = 0.196;
  bool negate = false;
  Mode mode = Mode::trinary;
  std::array<double, 2> origin{};
};

enum class Occupancy { free, occupied, unknown };

// map_server's rule for a cell of colour `v` (the mean of its colour
// channels, 0 to 255) and `alpha` (255: opaque). Trinary and scale take
// p = (255 - v) / 255 (v / 255 with negate): above occupied_thresh it is
// occupied, below free_thresh free; between them trinary says unknown and
// scale grades the occupancy, which with three classes is unknown too, and
// scale also takes a cell that is not opaque as unknown. Raw takes v as the
// occupancy in percent (negate does not apply), over 100 unknown.
Occupancy occupancy(const RosMap& m, double v, double alpha) {
  double p = 0.0;
  if (m.mode == Mode::raw) {
    if (v > 100.0) return Occupancy::unknown;
    p = v / 100.0;
  } else {
    if (m.mode == Mode::scale && alpha < 255.0) return Occupancy::unknown;
    p = m.negate ? v / 255.0 : (255.0 - v) / 255.0;
  }
  return p > m.occupied ? Occupancy::occupied : p < m.free ? Occupancy::free : Occupancy::unknown;
}

RosMap read_yaml(const MapImportOptions& options) {
  const RosYaml y(options.source);
  RosMap m;
  const YAML::Node image = y.need("image");
  const std::string name = y.text(image, "image", "the image's file name (relative to the YAML)");
  m.image = name;
  if (m.image.is_relative()) m.image = std::filesystem::path(options.source).parent_path() / m.image;
  if (const auto problem = local_file_problem(m.image.string(), false))
    y.fail(image.Mark(), "'image': " + *problem + " (a ROS map's image is a file beside its YAML)");

  const YAML::Node resolution = y.need("resolution");
  m.resolution = y.number(resolution, "resolution", "a positive number of metres per cell");
  if (!(m.resolution >= kMinResolution))
    y.fail(resolution.Mark(),
           "'resolution': expected at least 0.001 metres per cell (the world is written in "
           "millimetres), found " +
               resolution.Scalar());

  const YAML::Node origin = y.need("origin");
  if (!origin.IsSequence() || origin.size() < 2 || origin.size() > 3)
    y.fail(origin.Mark(), "'origin': expected [x, y, yaw] in metres and radians");
  m.origin = {y.number(origin[0], "origin[0]", "a number of metres"),
              y.number(origin[1], "origin[1]", "a number of metres")};
  if (origin.size() == 3) y.number(origin[2], "origin[2]", "a yaw in radians");

  if (const YAML::Node n = y.optional("negate"); n.IsDefined()) {
    const std::string t = y.text(n, "negate", "0 or 1");
    if (t != "0" && t != "1" && t != "true" && t != "false")
      y.fail(n.Mark(), "'negate': expected 0 or 1, found '" + t + "'");
    m.negate = t == "1" || t == "true";
  }
  const auto threshold = [&](const char* key, double& value) {
    const YAML::Node n = y.optional(key);
    if (!n.IsDefined()) return;
    value = y.number(n, key, "a probability from 0 to 1");
    if (value < 0.0 || value > 1.0)
      y.fail(n.Mark(), std::string("'") + key + "': expected a probability from 0 to 1, found " + n.Scalar());
  };
  if (const YAML::Node n = y.optional("mode"); n.IsDefined()) {
    const std::string t = y.text(n, "mode", "trinary, scale or raw");
    if (t == "trinary")
      m.mode = Mode::trinary;
    else if (t == "scale")
      m.mode = Mode::scale;
    else if (t == "raw")
      m.mode = Mode::raw;
    else
      y.fail(n.Mark(), "'mode': expected trinary, scale or raw, found '" + t + "'");
  }
  threshold("occupied_thresh", m.occupied);
  threshold("free_thresh", m.free);
  if (!(m.free < m.occupied)) {
    const YAML::Node at =
        y.optional("free_thresh").IsDefined() ? y.optional("free_thresh") : y.optional("occupied_thresh");
    y.fail(at.Mark(), "'free_thresh' (" + core::number_text(m.free) + ") must be below 'occupied_thresh' (" +
                          core::number_text(m.occupied) + ")");
  }
  return m;
}

}  // namespace

SourceData read_ros_map(const MapImportOptions& options) {
  const RosMap m = read_yaml(options);
  GDALDatasetUniquePtr dataset(GDALDataset::Open(m.image.string().c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY,
                                                 local_drivers(true), nullptr, nullptr));
  if (!dataset)
    throw MapImportError(options.source, "cannot open its image '" + m.image.string() +
                                             "' as PGM, PNG, BMP, JPEG, "
                                             "GIF or GeoTIFF (" +
                                             QuietGdal::last_message() + ")");
  if (dataset->GetRasterCount() < 1)
    throw MapImportError(options.source, "its image '" + m.image.string() + "' has no band");
  const int columns = dataset->GetRasterXSize(), rows = dataset->GetRasterYSize();
  const std::array<double, 6> gt{m.origin[0], m.resolution, 0.0, m.origin[1] + rows * m.resolution, 0.0, -m.resolution};
  const Window w = window_of(options, gt, columns, rows);
  if (w.columns == 0 || w.rows == 0) throw MapImportError(options.source, "the box holds none of the map's cells");
  // A colour image's cell is the mean of its colour channels, as map_server takes it; its alpha apart.
  std::vector<double> values, alpha;
  int colours = 0;
  for (int b = 1; b <= dataset->GetRasterCount(); ++b) {
    GDALRasterBand& band = *dataset->GetRasterBand(b);
    std::vector<double> read = read_band(options, band, w);
    if (band.GetColorInterpretation() == GCI_AlphaBand) {
      alpha = std::move(read);
    } else if (values.empty()) {
      values = std::move(read);
      colours = 1;
    } else {
      for (std::size_t i = 0; i < values.size(); ++i) values[i] += read[i];
      ++colours;
    }
  }
  if (values.empty()) throw MapImportError(options.source, "its image '" + m.image.string() + "' has no colour band");
  if (colours > 1)
    for (double& v : values) v /= colours;

  // map_server's rule for the mode, then the class table (free, occupied, unknown).
  std::map<std::string, std::string> kind_of{{"free", options.kind}, {"occupied", "obstacle"}, {"unknown", "obstacle"}};
  std::map<std::string, bool> given;
  for (const auto& [name, kind] : options.classes) {
    if (!kind_of.count(name))
      throw MapImportError(options.source,
                           "--classes: a ROS map's classes are free, occupied and unknown, found '" + name + "'");
    if (given[name]) throw MapImportError(options.source, "--classes: '" + name + "' is given twice");
    given[name] = true;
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
    const Occupancy o = occupancy(m, values[i], alpha.empty() ? 255.0 : alpha[i]);
    grid.cells[i] = static_cast<GByte>(o == Occupancy::occupied ? occupied_id
                                       : o == Occupancy::free   ? free_id
                                                                : unknown_id);
  }
  SourceData data = polygonise(options, grid, "the map's image");
  data.extent = grid_extent(gt, columns, rows);
  return data;
}

}  // namespace itplan::maps::map
