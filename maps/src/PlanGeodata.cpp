#include "MapSources.hpp"

#include <ogrsf_frmts.h>

#include <itplan/io/OutputFile.hpp>
#include <itplan/maps/Georef.hpp>
#include <itplan/maps/PlanGeodata.hpp>

#include <map>
#include <span>

namespace itplan::maps {
namespace {

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using Dataset = std::unique_ptr<GDALDataset, DatasetCloser>;

struct Field {
  const char* name;
  OGRFieldType type;
};
const Field kSubtaskFields[] = {{"kind", OFTString},
                                {"task", OFTString},
                                {"index", OFTInteger},
                                {"robot", OFTString},
                                {"agent_type", OFTString},
                                {"start_time", OFTReal},
                                {"end_time", OFTReal},
                                {"duration", OFTReal},
                                {"handoff_template", OFTString},
                                {"handoff_placement", OFTInteger}};
const Field kHandoffFields[] = {{"kind", OFTString},       {"task", OFTString},   {"number", OFTInteger},
                                {"robot", OFTString},      {"to", OFTString},     {"time", OFTReal},
                                {"end_time", OFTReal},     {"duration", OFTReal}, {"template", OFTString},
                                {"placement", OFTInteger}, {"cost", OFTReal}};

class Writer {
 public:
  Writer(const std::optional<geometry::Georef>& georef, const std::filesystem::path& path)
      : origin_(georef ? georef->origin : geometry::Point2(0, 0)), path_(path) {
    if (georef && !georef->crs.empty() && georef->crs != "local") {
      srs_.reset(new OGRSpatialReference());
      if (srs_->SetFromUserInput(georef->crs.c_str()) != OGRERR_NONE)
        throw GeorefError("world.georef.crs '" + georef->crs + "' is not a CRS GDAL knows");
      srs_->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    }
    // Without a georef a GeoPackage would say "Undefined geographic SRS",
    // and QGIS would read the metres as degrees: an engineering CRS in
    // metres says what they are. (GeoJSON has no such CRS; it stays plain.)
    local_.reset(new OGRSpatialReference());
    local_->SetLocalCS("itplan local metres");
    local_->SetLinearUnits(SRS_UL_METER, 1.0);
  }

  OGRLayer* layer(GDALDataset& d, const char* name, OGRwkbGeometryType type, std::span<const Field> a,
                  std::span<const Field> b = {}) const {
    char** options = nullptr;
    if (std::string(d.GetDriverName()) == "GeoJSON") options = CSLSetNameValue(options, "RFC7946", "NO");
    const bool geopackage = std::string(d.GetDriverName()) == "GPKG";
    OGRLayer* l = d.CreateLayer(name, srs_ ? srs_.get() : geopackage ? local_.get() : nullptr, type, options);
    CSLDestroy(options);
    if (!l) fail("cannot make the layer '" + std::string(name) + "'");
    std::map<std::string, bool> made;
    for (const auto list : {a, b})
      for (const Field& f : list) {
        if (made[f.name]) continue;
        made[f.name] = true;
        OGRFieldDefn defn(f.name, f.type);
        if (l->CreateField(&defn) != OGRERR_NONE) fail("cannot make the field '" + std::string(f.name) + "'");
      }
    return l;
  }

  geometry::Point2 placed(const geometry::Point2& p) const { return p + origin_; }

  void add(OGRLayer& l, OGRFeature& f) const {
    if (l.CreateFeature(&f) != OGRERR_NONE) fail("cannot write a feature");
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw OutputError("cannot write '" + path_.string() + "': " + what + " (" + map::QuietGdal::last_message() + ")");
  }

 private:
  geometry::Point2 origin_;
  std::filesystem::path path_;
  map::SpatialRef srs_;
  map::SpatialRef local_;  // for a GeoPackage without srs_
};

void set(OGRFeature& f, const char* field, const std::optional<double>& v) {
  if (v)
    f.SetField(field, *v);
  else
    f.SetFieldNull(f.GetFieldIndex(field));
}

void subtask_features(const Writer& w, OGRLayer& layer, const io::PlanRecord& plan) {
  for (const auto& s : plan.subtasks) {
    OGRFeature f(layer.GetLayerDefn());
    f.SetField("kind", "subtask");
    f.SetField("task", s.task.c_str());
    f.SetField("index", s.index);
    f.SetField("robot", s.robot.c_str());
    f.SetField("agent_type", s.agent_type.c_str());
    set(f, "start_time", s.start_time);
    set(f, "end_time", s.end_time);
    f.SetField("duration", s.duration);
    if (s.handoff) {
      f.SetField("handoff_template", s.handoff->template_name.c_str());
      f.SetField("handoff_placement", s.handoff->placement);
    } else {
      f.SetFieldNull(f.GetFieldIndex("handoff_template"));
      f.SetFieldNull(f.GetFieldIndex("handoff_placement"));
    }
    OGRLineString line;
    for (const auto& p : s.path) {
      const geometry::Point2 q = w.placed(p.position());
      line.addPoint(q.x(), q.y());
    }
    f.SetGeometry(&line);
    w.add(layer, f);
  }
}

// A hand-off where the payload changes hands: between the giver's last pose and the receiver's first.
void handoff_features(const Writer& w, OGRLayer& layer, const io::PlanRecord& plan) {
  std::map<std::string, std::vector<const io::PlanRecord::Event*>> events;  // a task's hand-offs, in time order
  for (const auto& e : plan.events)
    if (e.kind == "handoff") events[e.task].push_back(&e);
  for (std::size_t k = 0; k + 1 < plan.subtasks.size(); ++k) {
    const auto& a = plan.subtasks[k];
    const auto& b = plan.subtasks[k + 1];
    if (!a.handoff || b.task != a.task || a.path.empty() || b.path.empty()) continue;
    OGRFeature f(layer.GetLayerDefn());
    f.SetField("kind", "handoff");
    f.SetField("task", a.task.c_str());
    f.SetField("number", a.index + 1);
    f.SetField("robot", a.robot.c_str());
    f.SetField("to", b.robot.c_str());
    f.SetField("template", a.handoff->template_name.c_str());
    f.SetField("placement", a.handoff->placement);
    f.SetField("cost", a.handoff->cost);
    const auto& scheduled = events[a.task];
    const auto* e = static_cast<std::size_t>(a.index) < scheduled.size() ? scheduled[a.index] : nullptr;
    set(f, "time", e ? std::optional<double>(e->time) : std::nullopt);
    set(f, "end_time", e ? std::optional<double>(e->time + e->duration) : std::nullopt);
    set(f, "duration", e ? std::optional<double>(e->duration) : std::nullopt);
    const geometry::Point2 spot = w.placed(0.5 * (a.path.back().position() + b.path.front().position()));
    OGRPoint point(spot.x(), spot.y());
    f.SetGeometry(&point);
    w.add(layer, f);
  }
}

}  // namespace

void write_plan_geodata(const io::PlanRecord& plan, const std::optional<geometry::Georef>& georef,
                        const std::filesystem::path& path, GeodataFormat format) {
  map::register_gdal();
  map::QuietGdal quiet;
  const Writer w(georef, path);
  // GDAL makes files (a GeoPackage is a database): never a device or FIFO.
  const io::OutputPlace place = io::output_place(path);
  if (place.kind != io::OutputKind::file) w.fail("GeoJSON and GeoPackage are written to files, not devices or FIFOs");
  io::PartialFile file(path, place);
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName(format == GeodataFormat::geojson ? "GeoJSON" : "GPKG");
  if (!driver) w.fail("GDAL has no driver for it");
  {
    Dataset d(driver->Create(file.partial().c_str(), 0, 0, 0, GDT_Unknown, nullptr));
    if (!d) w.fail("cannot make the file");
    const std::span<const Field> subtask(kSubtaskFields), handoff(kHandoffFields);
    if (format == GeodataFormat::geojson) {
      // One layer of both kinds: GeoJSON holds one collection a file.
      OGRLayer* l = w.layer(*d, "plan", wkbUnknown, subtask, handoff);
      subtask_features(w, *l, plan);
      handoff_features(w, *l, plan);
    } else {
      subtask_features(w, *w.layer(*d, "subtasks", wkbLineString, subtask), plan);
      handoff_features(w, *w.layer(*d, "handoffs", wkbPoint, handoff), plan);
    }
    d->FlushCache();
    if (CPLGetLastErrorType() >= CE_Failure) w.fail("cannot write it out");
  }  // closed here: GDAL writes GeoJSON's closing brackets on close
  file.commit();
}

}  // namespace itplan::maps
