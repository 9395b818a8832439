#include "MapSources.hpp"

#include <cpl_error.h>
#include <ogrsf_frmts.h>

#include <cmath>
#include <mutex>

namespace itplan::maps::map {

QuietGdal::QuietGdal() {
  CPLPushErrorHandler(CPLQuietErrorHandler);
  CPLErrorReset();
}

QuietGdal::~QuietGdal() { CPLPopErrorHandler(); }

std::string QuietGdal::last_message() {
  const char* message = CPLGetLastErrorMsg();
  return message && *message ? message : "no reason given";
}

void register_gdal() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

namespace {

bool polygonal(const OGRGeometry& g) {
  switch (wkbFlatten(g.getGeometryType())) {
    case wkbPolygon:
    case wkbMultiPolygon:
    case wkbCurvePolygon:
    case wkbMultiSurface:
      return true;
    case wkbGeometryCollection: {
      const auto& c = *g.toGeometryCollection();
      for (int i = 0; i < c.getNumGeometries(); ++i)
        if (polygonal(*c.getGeometryRef(i))) return true;
      return false;
    }
    default:
      return false;
  }
}

bool layer_has_polygons(OGRLayer& layer) {
  const auto type = wkbFlatten(layer.GetGeomType());
  if (type == wkbPolygon || type == wkbMultiPolygon || type == wkbCurvePolygon || type == wkbMultiSurface) return true;
  if (type != wkbUnknown && type != wkbGeometryCollection) return false;
  layer.ResetReading();
  for (auto& feature : layer)  // GeoJSON and friends say "unknown": look
    if (const OGRGeometry* g = feature->GetGeometryRef(); g && polygonal(*g)) return true;
  return false;
}

std::string layer_names(GDALDataset& dataset) {
  std::string out;
  for (auto* layer : dataset.GetLayers()) out += (out.empty() ? "'" : ", '") + std::string(layer->GetName()) + "'";
  return out;
}

OGRLayer& choose_layer(GDALDataset& dataset, const MapImportOptions& options) {
  if (!options.layer.empty()) {
    OGRLayer* layer = dataset.GetLayerByName(options.layer.c_str());
    if (!layer)
      throw MapImportError(options.source,
                           "no layer '" + options.layer + "' (the source has " + layer_names(dataset) + ")");
    if (!layer_has_polygons(*layer))
      throw MapImportError(options.source, "layer '" + options.layer + "' holds no polygons");
    return *layer;
  }
  for (auto* layer : dataset.GetLayers())
    if (layer_has_polygons(*layer)) return *layer;
  throw MapImportError(options.source, "no layer holds polygons (the source has " + layer_names(dataset) + ")");
}

std::string field_names(const OGRFeatureDefn& defn) {
  std::string out;
  for (int i = 0; i < defn.GetFieldCount(); ++i)
    out += (i ? ", " : "") + std::string(defn.GetFieldDefn(i)->GetNameRef());
  return out.empty() ? "none" : out;
}

}  // namespace

SourceData read_vector(GDALDataset& dataset, const MapImportOptions& options) {
  OGRLayer& layer = choose_layer(dataset, options);
  SourceData data;
  data.what = "layer '" + std::string(layer.GetName()) + "'";
  if (const OGRSpatialReference* srs = layer.GetSpatialRef()) data.srs.reset(srs->Clone());
  OGREnvelope extent;
  CPLErrorReset();
  if (layer.GetExtent(&extent, TRUE) != OGRERR_NONE) {
    if (CPLGetLastErrorType() == CE_None)
      throw MapImportError(options.source, data.what + " has no extent: every geometry in it is empty");
    throw MapImportError(options.source, data.what + ": its extent cannot be read (" + QuietGdal::last_message() + ")");
  }
  data.extent = {extent.MinX, extent.MinY, extent.MaxX, extent.MaxY};
  for (const double v : data.extent)
    if (!std::isfinite(v))
      throw MapImportError(options.source, data.what + ": its extent holds a coordinate that is not a finite number");

  int kind_field = -1;
  if (!options.kind_field.empty()) {
    kind_field = layer.GetLayerDefn()->GetFieldIndex(options.kind_field.c_str());
    if (kind_field < 0)
      throw MapImportError(options.source, data.what + " has no attribute '" + options.kind_field +
                                               "' (its attributes: " + field_names(*layer.GetLayerDefn()) + ")");
  }
  if (options.bbox) {
    const auto& b = *options.bbox;
    layer.SetSpatialFilterRect(b[0], b[1], b[2], b[3]);
  }
  layer.ResetReading();
  CPLErrorReset();
  for (auto& feature : layer) {
    options.stop.check();
    const OGRGeometry* g = feature->GetGeometryRef();
    if (!g || g->IsEmpty() || !polygonal(*g)) continue;
    SourceFeature f;
    f.id = feature->GetFID();
    f.geometry.reset(g->hasCurveGeometry() ? g->getLinearGeometry() : g->clone());
    f.geometry->flattenTo2D();
    f.kind = options.kind;
    if (kind_field >= 0) {
      f.kind = feature->IsFieldSetAndNotNull(kind_field) ? feature->GetFieldAsString(kind_field) : "";
      if (f.kind.empty())
        throw MapImportError(options.source, data.what + ", feature " + std::to_string(f.id) + ": attribute '" +
                                                 options.kind_field +
                                                 "' is empty; expected a terrain kind or 'obstacle'");
    }
    data.features.push_back(std::move(f));
  }
  // A truncated or damaged file ends the features early, with an error.
  if (CPLGetLastErrorType() >= CE_Failure)
    throw MapImportError(options.source, data.what + ": its features cannot all be read (" + QuietGdal::last_message() +
                                             "); is the file complete?");
  layer.SetSpatialFilter(nullptr);
  return data;
}

}  // namespace itplan::maps::map
