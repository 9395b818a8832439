// import-map: vector files written here (GeoJSON), a PGM raster, a ROS map;
// reprojection against the meridian arc; repair, slivers, kinds; every bad
// input of docs/formats.md section 6 as the command line reports it.
#include "support/Command.hpp"
#include "support/Geodesy.hpp"
#include "support/MapFiles.hpp"

#include <itplan/geometry/PolygonCheck.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/maps/MapImport.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace itplan::test {
namespace {

std::string feature(const std::string& coordinates, const std::string& properties = "{}") {
  return R"({"type": "Feature", "properties": )" + properties + R"(, "geometry": {"type": "Polygon", "coordinates": )" +
         coordinates + "}}";
}

std::string geojson(const std::string& name, const std::vector<std::string>& features) {
  std::string text = R"({"type": "FeatureCollection", "features": [)";
  for (std::size_t i = 0; i < features.size(); ++i) text += (i ? ", " : "") + features[i];
  return write_temp(name, text + "]}");
}

double area(const geometry::Polygon& p) { return std::abs(geometry::signed_area(p)); }

double kind_area(const geometry::World& w, const std::string& kind) {
  double sum = 0.0;
  for (const auto& r : w.terrain) {
    if (r.kind != kind) continue;
    sum += area(r.polygon);
    for (const auto& h : r.holes) sum -= area(h);
  }
  return sum;
}

double obstacle_area(const geometry::World& w) {
  double sum = 0.0;
  for (const auto& o : w.obstacles) sum += area(o.polygon);
  return sum;
}

TEST(MapImport, GeoJsonIsReprojectedToTheUtmZoneOfTheBoxAndShiftedToTheOrigin) {
  // An island with a notch whose tip is at 75 W, 40 N: zone 18's central meridian.
  const std::string file =
      geojson("itplan-island.geojson",
              {feature("[[[-75.005, 39.995], [-74.995, 39.995], [-74.995, 40.005], [-75.0, 40.0], [-75.005, 40.005], "
                       "[-75.005, 39.995]]]")});
  maps::MapImportOptions o;
  o.source = file;
  o.bbox = std::array<double, 4>{-75.01, 39.99, -74.99, 40.01};
  const maps::ImportedMap map = maps::import_map(o);
  ASSERT_TRUE(map.world.georef);
  EXPECT_EQ(map.world.georef->crs, "EPSG:32618");
  EXPECT_EQ(map.name, "itplan-island");
  EXPECT_EQ(map.world.default_terrain, "water");
  ASSERT_EQ(map.world.terrain.size(), 1u);
  EXPECT_EQ(map.world.terrain[0].kind, "land");
  EXPECT_EQ(map.world.terrain[0].polygon.size(), 5u);
  // 0.02 degrees of longitude at 40 N is about 1,706 m, of latitude about 2,221 m.
  EXPECT_NEAR(map.world.bounds.width(), 1706, 10);
  EXPECT_NEAR(map.world.bounds.height(), 2221, 10);
  const geometry::Point2 tip(500000.0, utm_northing_on_central_meridian(40.0));
  double nearest = 1e9;
  for (const auto& p : map.world.terrain[0].polygon)
    nearest = std::min(nearest, (p + map.world.georef->origin - tip).norm());
  EXPECT_LT(nearest, 0.01) << "the notch's tip is not where UTM puts 75 W, 40 N";
  for (const auto& p : map.world.terrain[0].polygon) EXPECT_TRUE(map.world.bounds.contains(p));
}

TEST(MapImport, KindsComeFromAnAttributeObstaclesIncluded) {
  const std::string file =
      geojson("itplan-kinds.geojson",
              {feature("[[[0.0, 0.0], [0.001, 0.0], [0.001, 0.001], [0.0, 0.001], [0.0, 0.0]]]", R"({"use": "marsh"})"),
               feature("[[[0.002, 0.0], [0.003, 0.0], [0.003, 0.001], [0.002, 0.001], [0.002, 0.0]]]",
                       R"({"use": "obstacle"})")});
  maps::MapImportOptions o;
  o.source = file;
  o.kind_field = "use";
  o.crs = "EPSG:32631";
  o.bbox = std::array<double, 4>{-0.001, -0.001, 0.004, 0.002};
  const maps::ImportedMap map = maps::import_map(o);
  ASSERT_EQ(map.world.terrain.size(), 1u);
  EXPECT_EQ(map.world.terrain[0].kind, "marsh");
  ASSERT_EQ(map.world.obstacles.size(), 1u);
  EXPECT_EQ(map.world.georef->crs, "EPSG:32631");
  // About 111 m x 111 m each, near the equator.
  EXPECT_NEAR(area(map.world.terrain[0].polygon), 111.3 * 110.6, 200);
  EXPECT_NEAR(obstacle_area(map.world), 111.3 * 110.6, 200);
}

TEST(MapImport, InvalidRingsAreRepairedAndSliversDropped) {
  // A bow-tie (edges cross at its centre) and a 1 m x 1 m scrap, simplified by 5 m.
  const std::string file =
      geojson("itplan-repair.geojson",
              {feature("[[[0.0, 0.0], [0.002, 0.002], [0.002, 0.0], [0.0, 0.002], [0.0, 0.0]]]"),
               feature("[[[0.003, 0.0], [0.00301, 0.0], [0.00301, 0.00001], [0.003, 0.00001], [0.003, 0.0]]]")});
  maps::MapImportOptions o;
  o.source = file;
  o.simplify = 5.0;
  o.bbox = std::array<double, 4>{-0.001, -0.001, 0.004, 0.003};
  const maps::ImportedMap map = maps::import_map(o);
  EXPECT_EQ(map.report.repaired, 1);
  EXPECT_EQ(map.report.slivers, 1);
  EXPECT_EQ(map.world.terrain.size(), 2u);  // the bow-tie's two triangles
  for (const auto& r : map.world.terrain) EXPECT_FALSE(geometry::check_polygon(r.polygon)) << "a ring is not simple";
}

TEST(MapImport, RasterCellsBecomeTheKindsTheirClassesName) {
  // 20 x 10 cells of 1 m: 8 columns of water (0), 12 of land (255).
  const std::string file = pgm("itplan-grid.pgm", 20, 10, [](int column, int) { return column < 8 ? 0 : 255; });
  maps::MapImportOptions o;
  o.source = file;
  o.classes = {{"0", "water"}, {"255", "land"}};
  const maps::ImportedMap map = maps::import_map(o);
  EXPECT_EQ(map.world.georef->crs, "local");
  EXPECT_DOUBLE_EQ(map.world.bounds.width(), 20.0);
  EXPECT_DOUBLE_EQ(map.world.bounds.height(), 10.0);
  EXPECT_NEAR(kind_area(map.world, "land"), 120.0, 1e-9);
  EXPECT_NEAR(kind_area(map.world, "water"), 80.0, 1e-9);
  EXPECT_EQ(map.world.kind_at({15.0, 5.0}), "land");
  EXPECT_EQ(map.world.kind_at({3.0, 5.0}), "water");
}

TEST(MapImport, RosMapWallsBecomeObstaclesWithoutHolesAroundAFreeRoom) {
  // 40 x 40 cells of 0.1 m from (-1, -2): free (254), a wall two cells thick
  // around a room (occupied, 0), and an unknown strip (205) on the left.
  const auto value = [](int c, int r) {
    if (c < 2) return 205;
    const bool outer = c >= 10 && c < 30 && r >= 10 && r < 30;
    const bool inner = c >= 12 && c < 28 && r >= 12 && r < 28;
    return outer && !inner ? 0 : 254;
  };
  const std::string image = pgm("itplan-room.pgm", 40, 40, value);
  const std::string yaml = write_temp("itplan-room.yaml", "image: " + fs::path(image).filename().string() +
                                                              "\nresolution: 0.1\norigin: [-1.0, -2.0, 0.0]\n"
                                                              "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  maps::MapImportOptions o;
  o.source = yaml;
  const maps::ImportedMap map = maps::import_map(o);
  EXPECT_EQ(map.world.georef->crs, "local");
  EXPECT_NEAR(map.world.georef->origin.x(), -1.0, 1e-9);
  EXPECT_NEAR(map.world.georef->origin.y(), -2.0, 1e-9);
  EXPECT_NEAR(map.world.bounds.width(), 4.0, 1e-9);
  EXPECT_GE(map.report.split_obstacles, 1);
  // Wall 20x20 - 16x16 cells, unknown 2x40 cells, at 0.01 m² each; cut pieces do not overlap.
  EXPECT_NEAR(obstacle_area(map.world), (400 - 256 + 80) * 0.01, 1e-6);
  // Row r of the image is y = 4 - (r + 0.5) * 0.1 in the world (row 0 at the top).
  const auto at = [](int c, int r) { return geometry::Point2((c + 0.5) * 0.1, 4.0 - (r + 0.5) * 0.1); };
  EXPECT_FALSE(in_obstacle(map.world, at(20, 20))) << "the room is walled in, not filled";
  EXPECT_EQ(map.world.kind_at(at(20, 20)), "land");
  EXPECT_TRUE(in_obstacle(map.world, at(11, 20)));
  EXPECT_TRUE(in_obstacle(map.world, at(0, 5)));
  EXPECT_FALSE(in_obstacle(map.world, at(5, 5)));
}

TEST(MapImport, TheWrittenFileLoadsOnceTypesAndRobotsAreAdded) {
  const std::string file = geojson(
      "itplan-shore.geojson", {feature("[[[0.0, 0.0], [0.0005, 0.0], [0.0005, 0.001], [0.0, 0.001], [0.0, 0.0]]]")});
  maps::MapImportOptions o;
  o.source = file;
  o.bbox = std::array<double, 4>{0.0, 0.0, 0.001, 0.001};
  const maps::ImportedMap map = maps::import_map(o);
  const std::string text = maps::imported_map_yaml(map, file) +
                           "agent_types:\n  truck: {terrain: [land], footprint: {box: [4, 2]}, speed: 2}\n"
                           "  boat: {terrain: [water], footprint: {box: [6, 2]}, speed: 3}\n"
                           "robots:\n  - {name: t1, type: truck, start: [20, 50, 0]}\n"
                           "  - {name: b1, type: boat, start: [90, 50, 0]}\n";
  const io::LoadedScenario loaded = io::load_scenario_text(text, "imported.yaml");
  ASSERT_TRUE(loaded.scenario.world.georef);
  EXPECT_EQ(loaded.scenario.world.georef->crs, map.world.georef->crs);
  EXPECT_EQ(loaded.scenario.world.georef->origin, map.world.georef->origin);
  EXPECT_EQ(loaded.scenario.world.terrain.size(), 1u);
  EXPECT_EQ(loaded.scenario.world.kind_at({20, 50}), "land");
  EXPECT_EQ(loaded.scenario.world.kind_at({90, 50}), "water");
}

TEST(MapImport, AMapLargerThanAScenarioFileMayHoldIsRefusedByTheLibrary) {
  // Five round islands of 50,000 vertices each (a polygon holds at most
  // 100,000): about 5 MiB of YAML, over the loader's 4 MiB.
  constexpr int kPoints = 50000, kIslands = 5;
  std::vector<std::string> islands;
  char point[64];
  for (int k = 0; k < kIslands; ++k) {
    std::string ring = "[[";
    for (int i = 0; i <= kPoints; ++i) {
      const double a = 2 * std::numbers::pi * (i % kPoints) / kPoints;
      std::snprintf(point, sizeof point, "%s[%.9f, %.9f]", i ? ", " : "", 0.05 * k + 0.02 * std::cos(a),
                    0.02 * std::sin(a));
      ring += point;
    }
    islands.push_back(feature(ring + "]]"));
  }
  maps::MapImportOptions o;
  o.source = geojson("itplan-huge.geojson", islands);
  const maps::ImportedMap map = maps::import_map(o);
  EXPECT_EQ(map.report.vertices, kPoints * kIslands);
  try {
    maps::imported_map_yaml(map, o.source);
    FAIL() << "wrote a scenario larger than the loader reads";
  } catch (const maps::MapImportError& e) {
    EXPECT_NE(std::string(e.what()).find("more than a scenario file may hold (4 MiB)"), std::string::npos) << e.what();
  }
}

TEST(MapImport, AMalformedGeorefIsAnErrorAtItsKey) {
  const std::string text =
      "version: 1\nworld:\n  bounds: [0, 0, 10, 10]\n  default_terrain: land\n  georef: {crs: \"EPSG:32618\", "
      "origin: [1]}\nagent_types:\n  truck: {terrain: [land], footprint: {box: [2, 1]}, speed: 1}\nrobots:\n"
      "  - {name: t, type: truck, start: [5, 5, 0]}\n";
  try {
    io::load_scenario_text(text, "georef.yaml");
    FAIL() << "a georef origin of one number loaded";
  } catch (const io::InputError& e) {
    const auto& all = e.diagnostics();
    const auto d =
        std::find_if(all.begin(), all.end(), [](const io::Diagnostic& x) { return x.path == "world.georef.origin"; });
    ASSERT_NE(d, all.end()) << e.what();
    EXPECT_EQ(d->line, 5);
    EXPECT_NE(d->message.find("origin [x, y]"), std::string::npos) << d->message;
  }
}

struct BadMap {
  std::string args;     // after "import-map"
  std::string message;  // what stderr must say
};

// Test names show the command's arguments, not the struct's bytes, and name
// files without this process's scratch folder so that names stay put.
void PrintTo(const BadMap& bad, std::ostream* os) {
  std::string args = bad.args;
  const std::string folder = temp_dir().string() + "/";
  for (auto at = args.find(folder); at != std::string::npos; at = args.find(folder)) args.erase(at, folder.size());
  *os << args;
}

class MapImportRefuses : public ::testing::TestWithParam<BadMap> {};

TEST_P(MapImportRefuses, WithExitStatus2ANamedSourceAndNothingWritten) {
  const fs::path out = temp_path("itplan-refused-map.yaml");
  fs::remove(out);
  const CommandRun r = itplan("import-map " + GetParam().args + " --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
}

std::string island() {
  return geojson("itplan-bad-island.geojson",
                 {feature("[[[0.0, 0.0], [0.001, 0.0], [0.001, 0.001], [0.0, 0.001], [0.0, 0.0]]]")});
}

INSTANTIATE_TEST_SUITE_P(
    BadInput, MapImportRefuses,
    ::testing::Values(
        BadMap{write_temp("itplan-not-a-map.shp", "hello"), "GDAL cannot open it"},
        BadMap{write_temp("itplan-points.geojson",
                          R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},)"
                          R"( "geometry": {"type": "Point", "coordinates": [1, 2]}}]})"),
               "no layer holds polygons"},
        BadMap{island() + " --layer harbour", "no layer 'harbour'"},
        BadMap{island() + " --bbox 10 10 11 11", "holds no polygon of layer"},
        BadMap{island() + " --crs EPSG:999999", "unknown coordinate reference system 'EPSG:999999'"},
        BadMap{island() + " --crs EPSG:4326", "is not projected in metres"},
        BadMap{island() + " --kind-field use", "has no attribute 'use'"},
        BadMap{island() + " --bbox 1 1 0 0", "--bbox: expected XMIN YMIN XMAX YMAX"},
        BadMap{pgm("itplan-unclassed.pgm", 4, 4, [](int c, int) { return c < 2 ? 0 : 255; }),
               "no classes for its values (0, 255)"},
        BadMap{pgm("itplan-misclassed.pgm", 4, 4, [](int, int) { return 7; }) + " --classes 0=water",
               "no cell of raster band 1 has a value --classes names"},
        BadMap{pgm("itplan-badclass.pgm", 4, 4, [](int, int) { return 7; }) + " --classes water",
               "--classes: expected VALUE=KIND"},
        BadMap{write_temp("itplan-ros-noimage.yaml", "resolution: 0.1\norigin: [0, 0, 0]\n"), "needs 'image'"}));

TEST(MapImportCli, WritesTheFileAndSaysWhatItRead) {
  const fs::path out = temp_path("itplan-imported-island.yaml");
  fs::remove(out);
  const CommandRun r = itplan("import-map " + island() + " --out " + out.string() + " --name isle");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("isle: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("in EPSG:32631"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 polygon(s), 4 vertices from 1 feature(s)"), std::string::npos) << r.out;
  const std::string text = slurp(out);
  EXPECT_NE(text.find("georef: {crs: \"EPSG:32631\""), std::string::npos) << text;
  // validate names what the user is to add, and nothing about the world.
  const CommandRun v = itplan("validate " + out.string());
  EXPECT_EQ(v.status, 2);
  EXPECT_EQ(v.err.find("world"), std::string::npos) << v.err;
  EXPECT_NE(v.err.find("agent_types"), std::string::npos) << v.err;
  fs::remove(out);
}

}  // namespace
}  // namespace itplan::test
