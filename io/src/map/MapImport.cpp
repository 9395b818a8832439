// import-map's pipeline: read polygons with kinds (MapSources), reproject to
// a metric CRS, clip to the box's rectangle there, repair, simplify keeping
// topology, shift to (0, 0), round to millimetres, and check every ring as
// the loader will.
#include "MapSources.hpp"

#include <itplan/geometry/PolygonCheck.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/io/ScenarioWriter.hpp>

#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace itplan::io {
namespace {

using map::Geometry;
using map::SpatialRef;

constexpr double kPerMetre = 1000.0;   // coordinates are written in millimetres
constexpr double kMinArea = 1e-4;      // m²: what is left of a ring without simplification
constexpr long kMaxVertices = 400000;  // about what the loader's 4 MiB hold; stops early on a huge map

SpatialRef spatial_ref(const std::string& text) {
  SpatialRef srs(new OGRSpatialReference());
  if (srs->SetFromUserInput(text.c_str()) != OGRERR_NONE) return nullptr;
  srs->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

struct Transform {
  std::unique_ptr<OGRCoordinateTransformation> ct;  // null: the identity
  void apply(OGRGeometry& g) const {
    if (ct && g.transform(ct.get()) != OGRERR_NONE) throw std::runtime_error(map::QuietGdal::last_message());
  }
};

Transform transform_between(const std::string& source, const OGRSpatialReference& from, const OGRSpatialReference& to) {
  Transform t;
  t.ct.reset(OGRCreateCoordinateTransformation(&from, &to));
  if (!t.ct)
    throw MapImportError(source, "cannot transform from " + std::string(from.GetName()) + " to " + to.GetName() + " (" +
                                     map::QuietGdal::last_message() + ")");
  return t;
}

// The UTM zone of a point given in the source's CRS.
std::string utm_of(const std::string& source, const OGRSpatialReference& srs, double x, double y) {
  SpatialRef wgs84 = spatial_ref("EPSG:4326");
  const Transform to_degrees = transform_between(source, srs, *wgs84);
  if (!to_degrees.ct->Transform(1, &x, &y))
    throw MapImportError(source, "the box's centre has no longitude and latitude in " + std::string(srs.GetName()));
  const int zone = std::clamp(static_cast<int>(std::floor((x + 180.0) / 6.0)) + 1, 1, 60);
  return "EPSG:" + std::to_string((y >= 0 ? 32600 : 32700) + zone);
}

// The box's outline, densified so that its image under a projection bends as it should.
Geometry box_ring(const std::array<double, 4>& b) {
  auto* ring = new OGRLinearRing();
  constexpr int kSteps = 64;
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i < kSteps; ++i) {
      const double t = static_cast<double>(i) / kSteps;
      switch (side) {
        case 0:
          ring->addPoint(b[0] + t * (b[2] - b[0]), b[1]);
          break;
        case 1:
          ring->addPoint(b[2], b[1] + t * (b[3] - b[1]));
          break;
        case 2:
          ring->addPoint(b[2] - t * (b[2] - b[0]), b[3]);
          break;
        default:
          ring->addPoint(b[0], b[3] - t * (b[3] - b[1]));
          break;
      }
    }
  ring->closeRings();
  auto* polygon = new OGRPolygon();
  polygon->addRingDirectly(ring);
  return Geometry(polygon);
}

Geometry rectangle(const OGREnvelope& e) {
  auto* ring = new OGRLinearRing();
  ring->addPoint(e.MinX, e.MinY);
  ring->addPoint(e.MaxX, e.MinY);
  ring->addPoint(e.MaxX, e.MaxY);
  ring->addPoint(e.MinX, e.MaxY);
  ring->closeRings();
  auto* polygon = new OGRPolygon();
  polygon->addRingDirectly(ring);
  return Geometry(polygon);
}

void collect_polygons(const OGRGeometry& g, std::vector<const OGRPolygon*>& out) {
  const auto type = wkbFlatten(g.getGeometryType());
  if (type == wkbPolygon) {
    out.push_back(g.toPolygon());
  } else if (type == wkbMultiPolygon || type == wkbGeometryCollection) {
    const auto& c = *g.toGeometryCollection();
    for (int i = 0; i < c.getNumGeometries(); ++i) collect_polygons(*c.getGeometryRef(i), out);
  }
}

class Importer {
 public:
  explicit Importer(const MapImportOptions& options) : o_(options) {}

  ImportedMap run(map::SourceData data) {
    ImportedMap out;
    auto& report = out.report;
    const std::array<double, 4> box = o_.bbox.value_or(data.extent);
    choose_crs(data, box, out);
    const OGREnvelope rect = metric_rectangle(data, box);
    origin_ = {round(rect.MinX), round(rect.MinY)};
    const Geometry clip = rectangle(rect);
    // Rounding is monotone: no rounded point can leave the rounded bounds.
    out.world.bounds = {0.0, 0.0, round(rect.MaxX - origin_.x()), round(rect.MaxY - origin_.y())};
    out.world.default_terrain = o_.default_terrain;
    out.world.georef->origin = {origin_.x(), origin_.y()};
    report.source_crs = data.srs ? data.srs->GetName() : "";

    for (auto& f : data.features) {
      ++report.features;
      const std::string where = data.what + ", feature " + std::to_string(f.id);
      Geometry g = std::move(f.geometry);
      if (!g->IsValid()) {
        Geometry fixed(g->MakeValid());
        if (!fixed || fixed->IsEmpty() || !fixed->IsValid())
          throw MapImportError(o_.source, where + ": its rings are invalid and cannot be repaired (" +
                                              map::QuietGdal::last_message() + ")");
        g = std::move(fixed);
        ++report.repaired;
      }
      try {
        transform_.apply(*g);
      } catch (const std::runtime_error& e) {
        throw MapImportError(o_.source, where + ": cannot be reprojected (" + std::string(e.what()) + ")");
      }
      OGREnvelope e;
      g->getEnvelope(&e);
      if (!rect.Contains(e)) {
        if (!rect.Intersects(e)) continue;
        g.reset(g->Intersection(clip.get()));
        if (!g || g->IsEmpty()) continue;
      }
      if (o_.simplify > 0.0) {
        Geometry simple(g->SimplifyPreserveTopology(o_.simplify));
        if (simple) g = std::move(simple);
      }
      std::vector<const OGRPolygon*> parts;
      collect_polygons(*g, parts);
      for (const OGRPolygon* p : parts) add_polygon(*p, f.kind, where, out);
    }
    if (report.polygons == 0 && o_.bbox)
      throw MapImportError(o_.source, "the box [" + num(box[0]) + ", " + num(box[1]) + ", " + num(box[2]) + ", " +
                                          num(box[3]) + "] holds no polygon of " + data.what + " (its extent is [" +
                                          num(data.extent[0]) + ", " + num(data.extent[1]) + ", " +
                                          num(data.extent[2]) + ", " + num(data.extent[3]) + "])");
    if (report.polygons == 0) throw MapImportError(o_.source, data.what + " holds no polygon");
    out.name = o_.name.empty() ? std::filesystem::path(o_.source).stem().string() : o_.name;
    out.report.warnings = std::move(warnings_);
    return out;
  }

 private:
  static std::string num(double v) {
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
  }
  static double round(double v) { return std::round(v * kPerMetre) / kPerMetre; }  // the double nearest the mm

  void choose_crs(const map::SourceData& data, const std::array<double, 4>& box, ImportedMap& out) {
    out.world.georef.emplace();
    if (!data.srs) {
      if (!o_.crs.empty())
        throw MapImportError(o_.source, "it has no coordinate reference system, so it cannot be reprojected to " +
                                            o_.crs + "; leave out --crs to take its coordinates as metres");
      out.world.georef->crs = "local";
      return;
    }
    data.srs->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    const std::string crs =
        o_.crs.empty() ? utm_of(o_.source, *data.srs, (box[0] + box[2]) / 2, (box[1] + box[3]) / 2) : o_.crs;
    target_ = spatial_ref(crs);
    if (!target_) throw MapImportError(o_.source, "--crs: unknown coordinate reference system '" + crs + "'");
    if (!target_->IsProjected() || std::abs(target_->GetLinearUnits() - 1.0) > 1e-9)
      throw MapImportError(o_.source, "--crs: " + crs + " (" + target_->GetName() +
                                          ") is not projected in metres; give a metric CRS such as a UTM zone");
    transform_ = transform_between(o_.source, *data.srs, *target_);
    out.world.georef->crs = crs;
  }

  // The box's image in the metric CRS, as the smallest rectangle that holds it.
  OGREnvelope metric_rectangle(const map::SourceData& data, const std::array<double, 4>& box) {
    if (!(box[0] < box[2]) || !(box[1] < box[3]))
      throw MapImportError(o_.source, "the box is empty (" + data.what + " covers no area)");
    Geometry ring = box_ring(box);
    try {
      transform_.apply(*ring);
    } catch (const std::runtime_error& e) {
      throw MapImportError(o_.source, "the box cannot be reprojected (" + std::string(e.what()) + ")");
    }
    OGREnvelope e;
    ring->getEnvelope(&e);
    if (!std::isfinite(e.MinX) || !std::isfinite(e.MaxY) || !(e.MinX < e.MaxX) || !(e.MinY < e.MaxY))
      throw MapImportError(o_.source, "the box has no area once reprojected");
    return e;
  }

  // A ring as the world's: shifted, in millimetres, the closing point and repeats gone.
  std::optional<geometry::Polygon> ring_of(const OGRLinearRing& ring, const std::string& where, long& dropped) {
    geometry::Polygon out;
    const int n = ring.getNumPoints();
    for (int i = 0; i + 1 < n; ++i) {
      const geometry::Point2 p(round(ring.getX(i) - origin_.x()), round(ring.getY(i) - origin_.y()));
      if (out.empty() || p != out.back()) out.push_back(p);
    }
    while (out.size() > 1 && out.front() == out.back()) out.pop_back();
    const double min_area = o_.simplify > 0.0 ? o_.simplify * o_.simplify : kMinArea;
    if (out.size() < 3 || std::abs(geometry::signed_area(out)) < min_area) {
      ++dropped;
      return std::nullopt;
    }
    if (const auto problem = geometry::check_polygon(out)) {
      warnings_.push_back(where + ": a ring dropped, " + problem->message + " once rounded to millimetres");
      return std::nullopt;
    }
    return out;
  }

  void add_polygon(const OGRPolygon& p, const std::string& kind, const std::string& where, ImportedMap& out) {
    auto& report = out.report;
    if (kind == "obstacle" && p.getNumInteriorRings() > 0) {
      split_obstacle(p, where, out);
      return;
    }
    const auto outer = ring_of(*p.getExteriorRing(), where, report.slivers);
    if (!outer) return;
    std::vector<geometry::Polygon> holes;
    for (int i = 0; i < p.getNumInteriorRings(); ++i)
      if (auto hole = ring_of(*p.getInteriorRing(i), where, report.slivers)) holes.push_back(std::move(*hole));
    ++report.polygons;
    report.vertices += static_cast<long>(outer->size());
    for (const auto& h : holes) report.vertices += static_cast<long>(h.size());
    if (report.vertices > kMaxVertices)
      throw MapImportError(o_.source, "the map has more than " + std::to_string(kMaxVertices) +
                                          " vertices inside the box, more than a scenario file may hold: give "
                                          "--simplify METRES or a smaller --bbox");
    if (kind == "obstacle") {
      out.world.obstacles.push_back({*outer});
    } else {
      out.world.terrain.push_back({kind, *outer, std::move(holes)});
    }
  }

  // Obstacles have no holes: cut one with holes at its first hole's centre,
  // left and right, until no piece has one. The pieces' union is the obstacle.
  void split_obstacle(const OGRPolygon& p, const std::string& where, ImportedMap& out) {
    ++out.report.split_obstacles;
    OGREnvelope whole, hole;
    p.getEnvelope(&whole);
    p.getInteriorRing(0)->getEnvelope(&hole);
    const double cut = (hole.MinX + hole.MaxX) / 2;
    OGREnvelope left = whole, right = whole;
    left.MaxX = cut;
    right.MinX = cut;
    for (const OGREnvelope& side : {left, right}) {
      const Geometry half = rectangle(side);
      Geometry piece(p.Intersection(half.get()));
      if (!piece) continue;
      std::vector<const OGRPolygon*> parts;
      collect_polygons(*piece, parts);
      for (const OGRPolygon* part : parts) add_polygon(*part, "obstacle", where, out);
    }
  }

  const MapImportOptions& o_;
  SpatialRef target_;
  Transform transform_;
  geometry::Point2 origin_{0.0, 0.0};
  std::vector<std::string> warnings_;
};

bool is_ros_map(const std::string& source) {
  const std::string ext = std::filesystem::path(source).extension().string();
  return ext == ".yaml" || ext == ".yml";
}

}  // namespace

ImportedMap import_map(const MapImportOptions& options) {
  map::register_gdal();
  const map::QuietGdal quiet;
  if (options.kind.empty() || options.default_terrain.empty())
    throw MapImportError(options.source, "--kind and --default-terrain must name a kind");
  if (options.default_terrain == "obstacle")
    throw MapImportError(options.source, "--default-terrain: the rest of the box must be a terrain kind, not obstacle");
  std::error_code ec;
  if (options.source.rfind("/vsi", 0) != 0 && !std::filesystem::exists(options.source, ec))
    throw MapImportError(options.source, "no such file");
  map::SourceData data;
  if (is_ros_map(options.source)) {
    data = map::read_ros_map(options);
  } else {
    GDALDatasetUniquePtr dataset(GDALDataset::Open(
        options.source.c_str(), GDAL_OF_VECTOR | GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR, nullptr,
        nullptr, nullptr));
    if (!dataset)
      throw MapImportError(options.source,
                           "GDAL cannot open it as a vector or raster map (" + map::QuietGdal::last_message() + ")");
    if (dataset->GetLayerCount() > 0)
      data = map::read_vector(*dataset, options);
    else if (dataset->GetRasterCount() > 0)
      data = map::read_raster(*dataset, options);
    else
      throw MapImportError(options.source, "it holds neither layers nor raster bands");
  }
  return Importer(options).run(std::move(data));
}

std::string imported_map_yaml(const ImportedMap& map, const std::string& source) {
  const auto& r = map.report;
  std::ostringstream y;
  y << "# Imported by itplan import-map from " << std::filesystem::path(source).filename().string() << ": "
    << r.features << " feature(s), " << r.polygons << " polygon(s), " << r.vertices << " vertices";
  if (!r.source_crs.empty()) y << "; from " << r.source_crs;
  y << ".\n# Add agent_types, robots, templates, placements and tasks (itplan validate says what is missing).\n";
  y << "version: 1\nname: " << yaml_quoted(map.name) << "\n\n" << world_yaml(map.world);
  if (y.tellp() > static_cast<std::streamoff>(kMaxScenarioBytes))
    throw MapImportError(
        source, "the map has " + std::to_string(r.vertices) + " vertices (" +
                    std::to_string(static_cast<long>(y.tellp()) >> 20) + " MiB), more than a scenario file may hold (" +
                    std::to_string(kMaxScenarioBytes >> 20) + " MiB): give --simplify METRES or a smaller --bbox");
  return y.str();
}

std::vector<std::pair<std::string, std::string>> parse_classes(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw itplan::InputError("--classes: expected VALUE=KIND, found '" + item + "'");
    out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
  }
  if (out.empty()) throw itplan::InputError("--classes: expected VALUE=KIND,...");
  return out;
}

}  // namespace itplan::io
