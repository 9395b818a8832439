#include "ImportMapCommand.hpp"

#include "ExitStatus.hpp"
#include "OptionChecks.hpp"
#include "Outputs.hpp"

#include <itplan/io/PlanWriter.hpp>
#include <itplan/maps/MapImport.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace itplan::cli {
namespace {

struct ImportMapOptions {
  maps::MapImportOptions map;
  std::string out;
  std::vector<double> bbox;
  std::string classes;
  std::optional<double> time_limit;
};

// The output would overwrite the source (or, for a ROS map, its YAML).
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  if (std::filesystem::equivalent(a, b, ec)) return true;
  const auto ca = std::filesystem::weakly_canonical(a, ec);
  return !ec && ca == std::filesystem::weakly_canonical(b, ec) && !ec;
}

int run_import_map(ImportMapOptions options) {
  if (const auto problem = file_problem(options.out, {".yaml", ".yml"})) return refuse_output("--out", *problem);
  if (same_file(options.out, options.map.source))
    return refuse_output("--out", "'" + options.out + "' is the source itself; write the scenario to another file");
  remove_partials_on_signal({options.out});
  if (options.time_limit) options.map.stop = core::StopCondition::after(*options.time_limit);
  if (!options.bbox.empty()) {
    const auto& b = options.bbox;
    if (!(b[0] < b[2]) || !(b[1] < b[3])) {
      std::cerr << "itplan: --bbox: expected XMIN YMIN XMAX YMAX with XMIN < XMAX and YMIN < YMAX\n";
      return kBadInput;
    }
    options.map.bbox = std::array<double, 4>{b[0], b[1], b[2], b[3]};
  }
  try {
    if (!options.classes.empty()) options.map.classes = maps::parse_classes(options.classes);
    const maps::ImportedMap map = maps::import_map(options.map);
    const std::string yaml = maps::imported_map_yaml(map, options.map.source);
    for (const auto& w : map.report.warnings) std::cerr << options.map.source << ": warning: " << w << '\n';
    const std::filesystem::path out(options.out);
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
    io::write_file_atomically(out, yaml);
    const auto& r = map.report;
    const auto& b = map.world.bounds;
    char line[512];
    std::snprintf(line, sizeof line,
                  "%s: %.0f x %.0f m in %s (origin %.3f, %.3f): %ld polygon(s), %ld vertices from %ld feature(s); "
                  "%ld repaired, %ld sliver(s) dropped, %ld obstacle(s) with holes split\n",
                  map.name.c_str(), b.width(), b.height(), map.world.georef->crs.c_str(), map.world.georef->origin.x(),
                  map.world.georef->origin.y(), r.polygons, r.vertices, r.features, r.repaired, r.slivers,
                  r.split_obstacles);
    std::cout << line << "wrote " << out.string() << '\n';
    return kSolved;
  } catch (const maps::MapImportError& e) {
    std::cerr << e.what() << '\n';
    return kBadInput;
  } catch (const maps::MapImportStopped& e) {
    std::cerr << options.map.source << ": " << e.what() << " (--time-limit " << options.time_limit.value_or(0)
              << " s); give a larger --time-limit, --simplify METRES or a smaller --bbox\n";
    return kTimeout;
  } catch (const itplan::OutputError& e) {
    std::cerr << "itplan: --out: " << e.what() << '\n';
    return kBadInput;
  } catch (const itplan::InputError& e) {
    std::cerr << "itplan: " << e.what() << '\n';
    return kBadInput;
  }
}

}  // namespace

void add_import_map_command(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<ImportMapOptions>();
  CLI::App* cmd = app.add_subcommand("import-map", "Write a scenario whose world comes from a GIS file or a raster");
  cmd->add_option("SOURCE", o->map.source,
                  "Vector file GDAL reads (Shapefile, /vsizip/...zip, GeoJSON, GeoPackage), raster (GeoTIFF, PNG, "
                  "PGM) or ROS map YAML")
      ->required();
  cmd->add_option("--out", o->out, "Scenario file to write (.yaml)")->required();
  cmd->add_option("--layer", o->map.layer, "Vector layer (default: the first that holds polygons)");
  cmd->add_option("--bbox", o->bbox, "XMIN YMIN XMAX YMAX in the source's coordinates; everything is clipped to it")
      ->expected(4);
  cmd->add_option("--crs", o->map.crs, "Metric CRS of the output, e.g. EPSG:32618 (default: UTM of the box's centre)");
  cmd->add_option("--simplify", o->map.simplify, "Simplify by this many metres, keeping topology")
      ->check(metres_check());
  auto* kind = cmd->add_option("--kind", o->map.kind, "Kind of every polygon (default land)");
  auto* field = cmd->add_option("--kind-field", o->map.kind_field, "Attribute that holds each polygon's kind");
  kind->excludes(field);
  cmd->add_option("--default-terrain", o->map.default_terrain, "Kind of the rest of the box (default water)");
  cmd->add_option("--classes", o->classes,
                  "Raster cell value to kind or obstacle, VALUE=KIND,...; a ROS map's are free, occupied, unknown");
  cmd->add_option("--name", o->map.name, "The world's name (default: the source's file name)");
  cmd->add_flag("--keep-origin", o->map.keep_origin,
                "Keep the CRS's own coordinates (a ROS map's frame) instead of shifting the world to start at (0, 0)");
  cmd->add_option("--time-limit", o->time_limit,
                  "Seconds for reading, repairing and clipping; when they run out, nothing is written (exit 4)")
      ->check(seconds_check());
  cmd->callback([o, &run] { run = [o] { return run_import_map(*o); }; });
}

}  // namespace itplan::cli
