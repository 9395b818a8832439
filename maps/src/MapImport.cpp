// import-map's pipeline: read polygons with kinds (MapSources), reproject to
// a metric CRS, clip to the box's rectangle there, repair, simplify keeping
// topology, shift to (0, 0), round to millimetres, and check every ring as
// the loader will.
#include "GeosInterrupt.hpp"
#include "MapSources.hpp"

#include <itplan/core/Numbers.hpp>
#include <itplan/geometry/PolygonCheck.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/io/ScenarioWriter.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace itplan::maps {
namespace {

using map::Geometry;
using map::SpatialRef;

constexpr double kPerMetre = 1000.0;  // coordinates are written in millimetres
constexpr double kMinArea = 1e-4;     // m²: what is left of a ring without simplification
// UTM zones are defined from 80°S to 84°N; beyond, a projection bends the box out of shape.
constexpr double kUtmSouth = -80.0, kUtmNorth = 84.0;
constexpr double kMaxCoordinate = 1e6;  // the loader's limit of world coordinates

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

std::string degrees(double v) { return core::fixed_text(std::abs(v), 2) + "°" + (v >= 0 ? "N" : "S"); }

Geometry box_ring(const std::array<double, 4>& b);

// The UTM zone of the box's centre, the box given in the source's CRS; a
// box that reaches beyond the zones' latitudes is refused.
std::string utm_of(const std::string& source, const OGRSpatialReference& srs, const std::array<double, 4>& box) {
  SpatialRef wgs84 = spatial_ref("EPSG:4326");
  const Transform to_degrees = transform_between(source, srs, *wgs84);
  double x = (box[0] + box[2]) / 2, y = (box[1] + box[3]) / 2;
  if (!to_degrees.ct->Transform(1, &x, &y) || !std::isfinite(x) || !std::isfinite(y))
    throw MapImportError(source, "the box's centre has no longitude and latitude in " + std::string(srs.GetName()));
  Geometry outline = box_ring(box);
  if (outline->transform(to_degrees.ct.get()) == OGRERR_NONE) {
    OGREnvelope e;
    outline->getEnvelope(&e);
    if (!(e.MinY >= -90.0 && e.MaxY <= 90.0 && e.MinX >= -360.0 && e.MaxX <= 360.0))
      throw MapImportError(source, "the box lies outside the earth's longitudes and latitudes in " +
                                       std::string(srs.GetName()) +
                                       ": are the source's coordinates in that CRS? Give --crs, or fix its CRS");
    if (e.MinY < kUtmSouth || e.MaxY > kUtmNorth)
      throw MapImportError(source, "the box reaches " + degrees(e.MinY < kUtmSouth ? e.MinY : e.MaxY) +
                                       ", beyond the UTM zones (80.00°S to 84.00°N) that import-map projects to by "
                                       "default: give --crs, e.g. EPSG:3413 (Arctic) or EPSG:3031 (Antarctic)");
  }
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

// The non-empty polygons of a geometry (an empty one has no exterior ring).
void collect_polygons(const OGRGeometry& g, std::vector<const OGRPolygon*>& out) {
  if (g.IsEmpty()) return;
  const auto type = wkbFlatten(g.getGeometryType());
  if (type == wkbPolygon) {
    if (g.toPolygon()->getExteriorRing()) out.push_back(g.toPolygon());
  } else if (type == wkbMultiPolygon || type == wkbGeometryCollection) {
    const auto& c = *g.toGeometryCollection();
    for (int i = 0; i < c.getNumGeometries(); ++i) collect_polygons(*c.getGeometryRef(i), out);
  }
}

class Importer {
 public:
  // `step` is kept up to date with what the import does, for a stop's message.
  Importer(const MapImportOptions& options, std::string& step) : o_(options), step_(step) {}

  ImportedMap run(map::SourceData data) {
    ImportedMap out;
    auto& report = out.report;
    const std::array<double, 4> box = o_.bbox.value_or(data.extent);
    choose_crs(data, box, out);
    const OGREnvelope rect = metric_rectangle(data, box);
    if (o_.keep_origin) {
      const double reach =
          std::max({std::abs(rect.MinX), std::abs(rect.MinY), std::abs(rect.MaxX), std::abs(rect.MaxY)});
      if (!(reach <= kMaxCoordinate))
        throw MapImportError(o_.source, "--keep-origin: the map reaches " + core::number_text(reach, 9) +
                                            " m from its CRS's origin, beyond the ±10^6 m a world's coordinates "
                                            "may take; without --keep-origin it is shifted to start at (0, 0)");
    } else {
      origin_ = {round(rect.MinX), round(rect.MinY)};
    }
    const Geometry clip = rectangle(rect);
    // Rounding is monotone: no rounded point can leave the rounded bounds.
    out.world.bounds = o_.keep_origin
                           ? geometry::Bounds{round(rect.MinX), round(rect.MinY), round(rect.MaxX), round(rect.MaxY)}
                           : geometry::Bounds{0.0, 0.0, round(rect.MaxX - origin_.x()), round(rect.MaxY - origin_.y())};
    out.world.default_terrain = o_.default_terrain;
    out.world.georef->origin = {origin_.x(), origin_.y()};
    report.source_crs = data.srs ? data.srs->GetName() : "";

    OGREnvelope source_box;  // in the source's coordinates
    source_box.MinX = box[0], source_box.MinY = box[1], source_box.MaxX = box[2], source_box.MaxY = box[3];
    long inside_vertices = 0;  // of features wholly inside the box, before repair
    for (auto& f : data.features) {
      o_.stop.check();
      ++report.features;
      const std::string where = data.what + ", feature " + std::to_string(f.id);
      Geometry g = std::move(f.geometry);
      // Repair and clipping never drop vertices of a feature inside the box:
      // without simplification, a map too large is refused before repairing it.
      if (o_.simplify <= 0.0) {
        OGREnvelope e;
        g->getEnvelope(&e);
        if (source_box.Contains(e)) inside_vertices += point_count(*g);
        if (inside_vertices > map::kMaxVertices) throw too_many_vertices();
      }
      step_ = "checking " + where;
      const bool valid = g->IsValid();
      o_.stop.check();  // an interrupted check answers "valid"
      if (!valid) {
        step_ = "repairing " + where;
        Geometry fixed(g->MakeValid());
        o_.stop.check();
        if (!fixed || fixed->IsEmpty() || !fixed->IsValid())
          throw MapImportError(o_.source, where + ": its rings are invalid and cannot be repaired (" +
                                              map::QuietGdal::last_message() + ")");
        g = std::move(fixed);
        ++report.repaired;
      }
      step_ = "reprojecting " + where;
      try {
        transform_.apply(*g);
      } catch (const std::runtime_error&) {
        throw MapImportError(o_.source, where + ": cannot be reprojected to " + out.world.georef->crs +
                                            " (its coordinates lie where the projection is not defined)");
      }
      OGREnvelope e;
      g->getEnvelope(&e);
      if (!rect.Contains(e)) {
        if (!rect.Intersects(e)) continue;
        step_ = "clipping " + where;
        g.reset(g->Intersection(clip.get()));
        o_.stop.check();
        if (!g || g->IsEmpty()) continue;
      }
      if (o_.simplify > 0.0) {
        step_ = "simplifying " + where;
        Geometry simple(g->SimplifyPreserveTopology(o_.simplify));
        o_.stop.check();
        if (simple) g = std::move(simple);
      }
      step_ = "reading " + where;
      std::vector<const OGRPolygon*> parts;
      collect_polygons(*g, parts);
      for (const OGRPolygon* p : parts) add_polygon(*p, f.kind, where, out);
    }
    o_.stop.check();
    if (report.polygons == 0) throw MapImportError(o_.source, no_polygon_message(data, box, report));
    out.name = o_.name.empty() ? std::filesystem::path(o_.source).stem().string() : o_.name;
    out.report.warnings = std::move(warnings_);
    return out;
  }

 private:
  static std::string num(double v) { return core::number_text(v, 10); }
  static double round(double v) { return std::round(v * kPerMetre) / kPerMetre; }  // the double nearest the mm

  static long point_count(const OGRGeometry& g) {
    const auto type = wkbFlatten(g.getGeometryType());
    if (type == wkbPolygon) {
      long n = 0;
      for (const auto* ring : *g.toPolygon()) n += ring->getNumPoints();
      return n;
    }
    if (type == wkbMultiPolygon || type == wkbGeometryCollection) {
      long n = 0;
      for (const auto* part : *g.toGeometryCollection()) n += point_count(*part);
      return n;
    }
    return 0;
  }

  MapImportError too_many_vertices() const {
    return MapImportError(o_.source, "the map has more than " + std::to_string(map::kMaxVertices) +
                                         " vertices inside the box, more than a scenario file may hold: give "
                                         "--simplify METRES or a smaller --bbox");
  }

  // Why nothing is left, as precisely as the counts tell.
  std::string no_polygon_message(const map::SourceData& data, const std::array<double, 4>& box,
                                 const MapImportReport& report) const {
    std::string why;
    if (report.features == 0 && o_.bbox)
      why = "the box [" + num(box[0]) + ", " + num(box[1]) + ", " + num(box[2]) + ", " + num(box[3]) +
            "] holds no polygon of " + data.what + " (its extent is [" + num(data.extent[0]) + ", " +
            num(data.extent[1]) + ", " + num(data.extent[2]) + ", " + num(data.extent[3]) + "])";
    else if (report.features == 0)
      why = data.what + " holds no polygon";
    else
      why = "no polygon is left of the " + std::to_string(report.features) + " feature(s) read";
    std::vector<std::string> causes;
    if (report.slivers > 0)
      causes.push_back(std::to_string(report.slivers) + " ring(s) dropped as slivers (fewer than 3 points, or " +
                       (o_.simplify > 0.0 ? "smaller than a square of --simplify, " + num(o_.simplify) +
                                                " m, a side; give a smaller --simplify)"
                                          : std::string("an area below 1 cm²)")));
    if (!warnings_.empty())
      causes.push_back(std::to_string(warnings_.size()) +
                       " ring(s) dropped once rounded to millimetres (first: " + warnings_.front() + ")");
    if (report.features > 0 && causes.empty()) causes.push_back("every feature lies outside the box once clipped");
    for (std::size_t i = 0; i < causes.size(); ++i) why += (i == 0 ? ": " : "; ") + causes[i];
    return why;
  }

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
    const std::string crs = o_.crs.empty() ? utm_of(o_.source, *data.srs, box) : o_.crs;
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
    for (const double v : box)
      if (!std::isfinite(v))
        throw MapImportError(o_.source, "the box [" + num(box[0]) + ", " + num(box[1]) + ", " + num(box[2]) + ", " +
                                            num(box[3]) + "] is not made of finite numbers (" + data.what +
                                            "'s extent or geotransform holds NaN or infinity)");
    if (!(box[0] < box[2]) || !(box[1] < box[3]))
      throw MapImportError(o_.source, "the box is empty (" + data.what + " covers no area)");
    Geometry ring = box_ring(box);
    try {
      transform_.apply(*ring);
    } catch (const std::runtime_error&) {
      throw MapImportError(o_.source, "the box cannot be reprojected to " + target_name() +
                                          " (it lies where the projection is not defined): give --crs or --bbox");
    }
    OGREnvelope e;
    ring->getEnvelope(&e);
    if (!std::isfinite(e.MinX) || !std::isfinite(e.MaxX) || !std::isfinite(e.MinY) || !std::isfinite(e.MaxY) ||
        !(e.MinX < e.MaxX) || !(e.MinY < e.MaxY))
      throw MapImportError(o_.source, "the box has no area once reprojected to " + target_name());
    // The loader's coordinates are within ±10^6 m; the world starts at (0, 0).
    const double most = scenario::ScenarioLimits::max_coordinate;
    if (e.MaxX - e.MinX > most || e.MaxY - e.MinY > most)
      throw MapImportError(o_.source, "the box is " + num((e.MaxX - e.MinX) / 1000) + " x " +
                                          num((e.MaxY - e.MinY) / 1000) + " km" +
                                          (target_ ? " in " + target_name() : std::string()) +
                                          ", more than the 1000 km (10^6 m) a world may span: give a smaller --bbox" +
                                          (target_ ? ""
                                                   : " (the source has no CRS: its coordinates are taken as "
                                                     "metres)"));
    return e;
  }

  std::string target_name() const { return target_ ? std::string(target_->GetName()) : std::string("metres"); }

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
    if (out.size() > scenario::ScenarioLimits::max_polygon_points)
      throw MapImportError(o_.source, where + ": a ring of " + std::to_string(out.size()) +
                                          " vertices, more than the " +
                                          std::to_string(scenario::ScenarioLimits::max_polygon_points) +
                                          " a scenario's polygon may have: give --simplify METRES");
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
    if (report.vertices > map::kMaxVertices) throw too_many_vertices();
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
      o_.stop.check();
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
  std::string& step_;
};

bool is_ros_map(const std::string& source) {
  const std::string ext = std::filesystem::path(source).extension().string();
  return ext == ".yaml" || ext == ".yml";
}

}  // namespace

namespace {

void check_options(const MapImportOptions& options) {
  if (options.kind.empty() || options.default_terrain.empty())
    throw MapImportError(options.source, "--kind and --default-terrain must name a kind");
  if (options.default_terrain == "obstacle")
    throw MapImportError(options.source, "--default-terrain: the rest of the box must be a terrain kind, not obstacle");
  for (const auto& [option, kind] : {std::pair<const char*, const std::string&>{"--kind", options.kind},
                                     {"--default-terrain", options.default_terrain}})
    if (const auto problem = kind_problem(kind)) throw MapImportError(options.source, option + (": " + *problem));
  for (const auto& [value, kind] : options.classes) {
    if (value.empty()) throw MapImportError(options.source, "--classes: expected VALUE=KIND, found an empty value");
    if (const auto problem = kind_problem(kind))
      throw MapImportError(options.source, "--classes: " + value + ": " + *problem);
  }
  if (!(options.simplify >= 0.0) || !std::isfinite(options.simplify))
    throw MapImportError(options.source, "--simplify: expected a finite number of metres, 0 or more");
  if (options.bbox)
    for (const double v : *options.bbox)
      if (!std::isfinite(v)) throw MapImportError(options.source, "--bbox: expected four finite numbers");
}

ImportedMap import_source(const MapImportOptions& options, std::string& step) {
  const std::string polygonising = "reading and polygonising the raster";
  step = "reading the source";
  map::SourceData data;
  if (is_ros_map(options.source)) {
    step = polygonising;
    data = map::read_ros_map(options);
  } else {
    GDALDatasetUniquePtr dataset(GDALDataset::Open(
        options.source.c_str(), GDAL_OF_VECTOR | GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR,
        map::local_drivers(false), nullptr, nullptr));
    if (!dataset)
      throw MapImportError(options.source,
                           "GDAL cannot open it as a vector or raster map (" + map::QuietGdal::last_message() + ")");
    if (dataset->GetLayerCount() > 0) {
      data = map::read_vector(*dataset, options);
    } else if (dataset->GetRasterCount() > 0) {
      step = polygonising;
      data = map::read_raster(*dataset, options);
    } else {
      throw MapImportError(options.source, "it holds neither layers nor raster bands");
    }
  }
  return Importer(options, step).run(std::move(data));
}

}  // namespace

ImportedMap import_map(const MapImportOptions& options) {
  map::register_gdal();
  const map::QuietGdal quiet;
  check_options(options);
  if (const auto problem = map::local_file_problem(options.source, true))
    throw MapImportError(options.source, *problem);
  const map::GeosStopWatch watch(options.stop);
  std::string step;
  try {
    return import_source(options, step);
  } catch (const core::Stopped& e) {
    throw MapImportStopped(
        e.reason,
        std::string(e.reason == core::StopReason::cancelled ? "cancelled while " : "the time limit ran out while ") +
            step);
  }
}

std::string imported_map_yaml(const ImportedMap& map, const std::string& source) {
  const auto& r = map.report;
  std::ostringstream y = core::text_stream();
  // A file name may hold any byte but '/': a newline would end the comment.
  std::string file = std::filesystem::path(source).filename().string();
  for (char& c : file)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  y << "# Imported by itplan import-map from " << file << ": " << r.features << " feature(s), " << r.polygons
    << " polygon(s), " << r.vertices << " vertices";
  if (!r.source_crs.empty()) y << "; from " << r.source_crs;
  y << ".\n# Add agent_types, robots, templates, placements and tasks (itplan validate says what is missing).\n";
  y << "version: 1\nname: " << io::yaml_quoted(map.name) << "\n\n" << io::world_yaml(map.world);
  if (y.tellp() > static_cast<std::streamoff>(io::kMaxScenarioBytes))
    throw MapImportError(
        source, "the map has " + std::to_string(r.vertices) + " vertices (" +
                    std::to_string(static_cast<long>(y.tellp()) >> 20) + " MiB), more than a scenario file may hold (" +
                    std::to_string(io::kMaxScenarioBytes >> 20) + " MiB): give --simplify METRES or a smaller --bbox");
  return y.str();
}

std::vector<std::pair<std::string, std::string>> parse_classes(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size() || item.find('=', eq + 1) != std::string::npos)
      throw itplan::InputError("--classes: expected VALUE=KIND, found '" + item + "'");
    const std::string value = item.substr(0, eq);
    for (const auto& [seen, kind] : out)
      if (seen == value)
        throw itplan::InputError("--classes: " + value + " is given twice ('" + kind + "' and '" + item.substr(eq + 1) +
                                 "')");
    out.emplace_back(value, item.substr(eq + 1));
  }
  if (out.empty()) throw itplan::InputError("--classes: expected VALUE=KIND,...");
  return out;
}

std::optional<std::string> kind_problem(const std::string& kind) {
  if (kind.empty()) return std::string("expected a terrain kind or 'obstacle', found an empty name");
  for (const char c : kind)
    if (c == '=' || c == ',' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      return "expected a terrain kind or 'obstacle' (a name without '=', ',' or control characters), found '" + kind +
             "'";
  return std::nullopt;
}

}  // namespace itplan::maps
