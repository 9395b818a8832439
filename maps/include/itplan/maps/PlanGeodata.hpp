// A plan put back on its map (docs/formats.md section 10): each subtask's
// path as a LineString and each hand-off as a Point, with their task,
// robots, times and template, in the world's georef CRS with its origin
// added back (plain local metres without a georef), as GeoJSON or a
// GeoPackage written by GDAL, so that it lies on the imported map in QGIS.
#pragma once

#include <itplan/geometry/World.hpp>
#include <itplan/io/PlanRecord.hpp>

#include <filesystem>
#include <optional>

namespace itplan::maps {

enum class GeodataFormat { geojson, gpkg };

// GeoJSON: one layer `plan` whose features have `kind` "subtask" or
// "handoff"; GeoPackage: the layers `subtasks` and `handoffs`. Written
// whole or not at all (through PATH.partial and a rename); an OutputError
// when it cannot be written, a GeorefError for a CRS GDAL does not know.
void write_plan_geodata(const io::PlanRecord& plan, const std::optional<geometry::Georef>& georef,
                        const std::filesystem::path& path, GeodataFormat format);

}  // namespace itplan::maps
