// import-map against hostile input: empty polygons, GDAL virtual
// files in a ROS map, repair without end, rasters whose outlines would not
// fit in memory, worlds the loader refuses, and every key of a ROS map YAML
// located. Each case failed (crashed, hung, fetched or wrote a bad world)
// before its fix.
#include "support/Command.hpp"

#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/maps/MapImport.hpp>

#include <geos_c.h>
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

namespace itplan::test {
namespace {

std::string polygon_feature(const std::string& coordinates) {
  return R"({"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": )" + coordinates +
         "}}";
}

std::string geojson_file(const std::string& name, const std::string& feature) {
  return write_temp(name, R"({"type": "FeatureCollection", "features": [)" + feature + "]}");
}

std::string checkerboard_pgm(const std::string& name, int n) {
  std::string text = "P5\n" + std::to_string(n) + " " + std::to_string(n) + "\n255\n";
  for (int row = 0; row < n; ++row)
    for (int column = 0; column < n; ++column) text += static_cast<char>((row + column) % 2 ? 255 : 0);
  const fs::path p = temp_path(name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// A 4 x 4 map: a free room (white) walled in (black).
std::string room_pgm(const std::string& name) {
  std::string text = "P5\n4 4\n255\n";
  for (int row = 0; row < 4; ++row)
    for (int column = 0; column < 4; ++column)
      text += static_cast<char>(row == 0 || row == 3 || column == 0 || column == 3 ? 0 : 255);
  const fs::path p = temp_path(name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

std::string ros_yaml(const std::string& name, const std::string& body) {
  room_pgm("itplan-room.pgm");
  return write_temp(name, body);
}

maps::MapImportError import_error(const maps::MapImportOptions& o) {
  try {
    maps::import_map(o);
  } catch (const maps::MapImportError& e) {
    return e;
  }
  ADD_FAILURE() << o.source << " was imported";
  return maps::MapImportError(o.source, "");
}

TEST(MapImportHardening, AnEmptyPolygonInACollectionIsSkipped) {
  const std::string csv =
      write_temp("itplan-empty-part.csv", "id,WKT\n1,\"MULTIPOLYGON (EMPTY, ((0 0,50 0,50 40,0 40,0 0)))\"\n");
  for (const std::string kind : {"land", "obstacle"}) {
    maps::MapImportOptions o;
    o.source = csv;
    o.kind = kind;
    o.default_terrain = kind == "land" ? "water" : "land";
    const maps::ImportedMap map = maps::import_map(o);
    EXPECT_EQ(map.report.polygons, 1) << kind;
    EXPECT_EQ(map.report.vertices, 4) << kind;
    EXPECT_EQ(map.world.bounds.width(), 50.0);
  }
}

TEST(MapImportHardening, ARosResolutionBelowAMillimetreIsRefusedAtItsKey) {
  maps::MapImportOptions o;
  o.source = ros_yaml("itplan-tiny.yaml", "image: itplan-room.pgm\nresolution: 1e-200\norigin: [0, 0, 0]\n");
  const auto e = import_error(o);
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 13);
  EXPECT_NE(e.message().find("at least 0.001 metres per cell"), std::string::npos) << e.what();
}

TEST(MapImportHardening, ARosImageIsAPlainLocalFileNeverAGdalVirtualFile) {
  for (const std::string image :
       {"/vsistdin/", "/vsicurl/http://127.0.0.1:9/map.png", "/vsizip//vsicurl/http://127.0.0.1:9/a.zip/m.png",
        "http://127.0.0.1:9/map.png", "/dev/stdin", "itplan-no-such-image.pgm"}) {
    maps::MapImportOptions o;
    o.source = ros_yaml("itplan-hostile-image.yaml", "image: \"" + image + "\"\nresolution: 0.05\norigin: [0, 0, 0]\n");
    const auto e = import_error(o);
    EXPECT_EQ(e.line(), 1) << image;
    EXPECT_EQ(e.column(), 8) << image;
    EXPECT_NE(e.message().find("'image': "), std::string::npos) << e.what();
  }
}

TEST(MapImportHardening, ASourceNamedByTheUserMayBeAnArchiveButNotAUrlOrStdin) {
  for (const std::string source : {"/vsistdin/", "/vsicurl/http://127.0.0.1:9/x.geojson", "http://127.0.0.1:9/x.json",
                                   "/vsizip//vsicurl/http://127.0.0.1:9/x.zip"}) {
    maps::MapImportOptions o;
    o.source = source;
    const auto e = import_error(o);
    EXPECT_TRUE(e.message().find("GDAL virtual file") != std::string::npos ||
                e.message().find("is a URL") != std::string::npos)
        << e.what();
  }
}

TEST(MapImportHardening, EveryKeyOfARosMapIsCheckedAtItsLine) {
  struct Case {
    std::string body, message;
    int line;
  };
  const std::string head = "image: itplan-room.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  for (const Case& c : std::vector<Case>{
           {head + "occupied_thresh: 5\n", "'occupied_thresh': expected a probability from 0 to 1, found 5", 4},
           {head + "free_thresh: -1\n", "'free_thresh': expected a probability from 0 to 1", 4},
           {head + "free_thresh: .nan\n", "'free_thresh': expected a probability from 0 to 1, found '.nan'", 4},
           {head + "free_thresh: 0.9\n", "'free_thresh' (0.9) must be below 'occupied_thresh' (0.65)", 4},
           {head + "negate: maybe\n", "'negate': expected 0 or 1", 4},
           {"image: itplan-room.pgm\nresolution: [1]\norigin: [0, 0, 0]\n", "'resolution': expected a positive", 2},
           {"image: itplan-room.pgm\nresolution: 0.05\norigin: 7\n", "'origin': expected [x, y, yaw]", 3},
           {"image: itplan-room.pgm\nresolution: 0.05\norigin: [a, 0]\n", "'origin[0]': expected a number", 3},
           {"- image\n- resolution\n", "expected a ROS map YAML: a mapping", 1},
           {"image: [x]\nresolution: 0.05\norigin: [0, 0]\n", "'image': expected the image's file name", 1},
           {"image: itplan-room.pgm\norigin: [0, 0]\n", "needs 'resolution'", 1},
           {"image: x\n  - : [\n", "not a ROS map YAML", 2},
       }) {
    maps::MapImportOptions o;
    o.source = ros_yaml("itplan-ros-keys.yaml", c.body);
    const auto e = import_error(o);
    EXPECT_NE(e.message().find(c.message), std::string::npos) << c.body << "\n" << e.what();
    EXPECT_EQ(e.line(), c.line) << c.body << "\n" << e.what();
    // No yaml-cpp internals in what users read.
    EXPECT_EQ(std::string(e.what()).find("invalid node"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("operator[]"), std::string::npos) << e.what();
  }
}

// A ring wound `turns` times around (10 E, 50 N) with a wobble: about n²
// self-crossings, whose repair by GEOS takes seconds.
std::string wound_ring(const std::string& name, int n, int turns) {
  std::string ring = "[[";
  char point[64];
  for (int k = 0; k <= n; ++k) {
    const double a = 2 * std::numbers::pi * turns * (k % n) / n, r = 0.01 * (1 + 0.1 * std::sin((k % n) * 0.37));
    std::snprintf(point, sizeof point, "%s[%.9f, %.9f]", k ? ", " : "", 10 + r * std::cos(a), 50 + r * std::sin(a));
    ring += point;
  }
  return geojson_file(name, polygon_feature(ring + "]]"));
}

// GEOS calls its interrupt callback inside its loops. This one, chained in
// front of whatever was registered (itplan's own, once an import ran),
// cancels the import's token once GEOS has been busy for a while and counts
// the calls that come after: GEOS stops at the next one when itplan asks it to.
std::atomic<long> g_calls{0}, g_calls_after_cancel{0};
std::atomic<const core::CancelToken*> g_token{nullptr};
GEOSInterruptCallback* g_previous = nullptr;

void counting_callback() {
  const long calls = ++g_calls;
  if (const auto* token = g_token.load()) {
    if (token->cancelled())
      ++g_calls_after_cancel;
    else if (calls > 200)
      token->cancel();
  }
  if (g_previous) g_previous();
}

TEST(MapImportHardening, RepairStopsInsideGeosWhenTheImportIsCancelled) {
  // Register itplan's own callback first (an import of anything), then ours in front of it.
  maps::MapImportOptions warm;
  warm.source = geojson_file("itplan-warm.geojson", polygon_feature("[[[0, 0], [0.001, 0], [0.001, 0.001], [0, 0]]]"));
  maps::import_map(warm);
  g_previous = GEOS_interruptRegisterCallback(&counting_callback);

  const core::CancelToken token;
  g_token = &token;
  maps::MapImportOptions o;
  o.source = wound_ring("itplan-wound.geojson", 20000, 7);
  o.stop.cancelled_by(token);
  try {
    maps::import_map(o);
    ADD_FAILURE() << "the cancelled import finished";
  } catch (const maps::MapImportStopped& e) {
    EXPECT_EQ(e.reason, core::StopReason::cancelled);
    // Cancelled inside GEOS's validity check or its repair of the ring.
    EXPECT_NE(std::string(e.what()).find("cancelled while checking layer 'itplan-wound', feature 0"), std::string::npos)
        << e.what();
  }
  g_token = nullptr;
  GEOS_interruptRegisterCallback(g_previous);
  EXPECT_GT(g_calls.load(), 200);
  // GEOS checks every few hundred steps; without the stop it would go on for
  // hundreds of thousands of calls.
  EXPECT_LE(g_calls_after_cancel.load(), 2);
}

TEST(MapImportHardening, ATimeLimitEndsAnImportAtTheCommandLineWithStatus4AndNothingWritten) {
  const std::string source = wound_ring("itplan-wound-cli.geojson", 40000, 7);
  const fs::path out = temp_path("itplan-wound.yaml");
  const CommandRun r = itplan("import-map " + source + " --out " + out.string() + " --time-limit 0.5");
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find("the time limit ran out while"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
}

TEST(MapImportHardening, WithoutSimplificationTooManyVerticesAreRefusedBeforeRepair) {
  // 500,000 points inside the box, wound: refused by counting, never repaired.
  maps::MapImportOptions o;
  o.source = wound_ring("itplan-wound-huge.geojson", 500000, 7);
  o.stop = core::StopCondition::after(60);
  const auto e = import_error(o);
  EXPECT_NE(e.message().find("more than 400000 vertices inside the box"), std::string::npos) << e.what();
}

TEST(MapImportHardening, ARasterWhoseOutlinesWouldNotFitIsRefusedBeforePolygonising) {
  // A 1024 x 1024 checkerboard: 4 million outline vertices, ~0.7 GB of GDAL features.
  maps::MapImportOptions o;
  o.source = checkerboard_pgm("itplan-checker.pgm", 1024);
  o.classes = {{"0", "land"}};
  auto e = import_error(o);
  EXPECT_NE(e.message().find("more than 400000 vertices inside the box (2097152 along its classes' outlines)"),
            std::string::npos)
      << e.what();
  o.simplify = 1.0;
  e = import_error(o);
  EXPECT_NE(e.message().find("more than the 2000000 import-map polygonises before simplifying"), std::string::npos)
      << e.what();
}

TEST(MapImportHardening, AWorldLargerThanTheLoaderTakesIsRefusedSayingHowLarge) {
  maps::MapImportOptions o;
  o.source = ros_yaml("itplan-huge-cells.yaml", "image: itplan-room.pgm\nresolution: 1e6\norigin: [0, 0, 0]\n");
  auto e = import_error(o);
  EXPECT_NE(e.message().find("the box is 4000 x 4000 km, more than the 1000 km (10^6 m) a world may span"),
            std::string::npos)
      << e.what();
  // Degrees: 30 x 15 degrees of Europe, some 2000 km wide in one UTM zone.
  o.source =
      geojson_file("itplan-europe.geojson", polygon_feature("[[[0, 40], [30, 40], [30, 55], [0, 55], [0, 40]]]"));
  e = import_error(o);
  EXPECT_NE(e.message().find("a world may span: give a smaller --bbox"), std::string::npos) << e.what();
}

TEST(MapImportHardening, ABoxBeyondTheUtmZonesNeedsACrs) {
  maps::MapImportOptions o;
  o.source =
      geojson_file("itplan-pole.geojson", polygon_feature("[[[-1, 88], [1, 88], [1, 89.5], [-1, 89.5], [-1, 88]]]"));
  const auto e = import_error(o);
  EXPECT_NE(e.message().find("beyond the UTM zones (80.00°S to 84.00°N)"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("give --crs"), std::string::npos) << e.what();
  o.crs = "EPSG:3413";  // north polar stereographic: the square stays a square
  const maps::ImportedMap map = maps::import_map(o);
  ASSERT_EQ(map.world.terrain.size(), 1u);
  EXPECT_GE(map.world.terrain[0].polygon.size(), 4u);
}

TEST(MapImportHardening, KindsAndClassesAreNamesTheLoaderTakes) {
  maps::MapImportOptions o;
  o.source = room_pgm("itplan-room-classes.pgm");
  for (const auto& [classes, message] :
       std::vector<std::pair<std::vector<std::pair<std::string, std::string>>, std::string>>{
           {{{"0", ""}}, "found an empty name"},
           {{{"0", "land=water"}}, "without '=', ',' or control characters"},
           {{{"0", "land"}, {"0.0", "water"}}, "the cell value 0 is given twice"},
           {{{"", "land"}}, "found an empty value"}}) {
    o.classes = classes;
    EXPECT_NE(import_error(o).message().find(message), std::string::npos) << message;
  }
  EXPECT_THROW(maps::parse_classes("0=land=water"), itplan::InputError);
  EXPECT_THROW(maps::parse_classes("0=land,0=water"), itplan::InputError);
  o.classes = {{"0", "obstacle"}};
  o.simplify = NAN;
  EXPECT_NE(import_error(o).message().find("--simplify: expected a finite number"), std::string::npos);
}

TEST(MapImportHardening, ASourceNameWithANewlineStaysInsideTheHeaderComment) {
  const std::string source =
      geojson_file("itplan-two\nversion: 9.geojson", polygon_feature("[[[0, 0], [0.001, 0], [0.001, 0.001], [0, 0]]]"));
  maps::MapImportOptions o;
  o.source = source;
  const std::string yaml = maps::imported_map_yaml(maps::import_map(o), source);
  EXPECT_EQ(yaml.find("\nversion: 9"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("from itplan-two?version: 9.geojson"), std::string::npos) << yaml;
}

TEST(MapImportHardening, TheCommandLineRefusesBadNumbersAndWritingOverItsSource) {
  const std::string ros = ros_yaml("itplan-room.yaml", "image: itplan-room.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n");
  const std::string before = slurp(ros);
  CommandRun r = itplan("import-map " + ros + " --out " + ros);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is the source itself"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(ros), before);
  const fs::path out = temp_path("itplan-room-out.yaml");
  for (const std::string bad : {"nan", "-1", "inf"}) {
    r = itplan("import-map " + ros + " --out " + out.string() + " --simplify " + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--simplify: expected a number of metres, 0 or more, found '" + bad + "'"), std::string::npos)
        << r.err;
    EXPECT_LT(r.err.size(), 200u) << r.err;  // no 309-digit range
  }
  r = itplan("import-map " + ros + " --out " + out.string() + " --classes free=land,free=water");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("free is given twice"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// Whatever polygons a GeoJSON holds, import-map either refuses them or
// writes a world the loader accepts: its only complaints are the sections
// the user is still to add.
RC_GTEST_PROP(MapImportHardening, NoImportedWorldIsRefusedByTheLoader, ()) {
  const double scale = std::pow(10.0, *rc::gen::inRange(-6, 3));  // degrees across: from 10 cm to the whole globe
  const double lon = *rc::gen::inRange(-170, 170), lat = *rc::gen::inRange(-79, 79);
  const int rings = *rc::gen::inRange(1, 4);
  std::string features;
  for (int r = 0; r < rings; ++r) {
    const int n = *rc::gen::inRange(3, 40);
    // Random points, so rings cross themselves as often as not.
    const auto xs = *rc::gen::container<std::vector<int>>(static_cast<std::size_t>(n), rc::gen::inRange(0, 1000));
    const auto ys = *rc::gen::container<std::vector<int>>(static_cast<std::size_t>(n), rc::gen::inRange(0, 1000));
    std::string ring = "[[";
    for (int k = 0; k <= n; ++k) {
      const auto i = static_cast<std::size_t>(k % n);
      char point[96];
      std::snprintf(point, sizeof point, "%s[%.12g, %.12g]", k ? ", " : "", lon + scale * xs[i] / 1000,
                    std::clamp(lat + scale * ys[i] / 1000, -89.9, 89.9));
      ring += point;
    }
    features += (r ? ", " : "") + polygon_feature(ring + "]]");
  }
  maps::MapImportOptions o;
  o.source = write_temp("itplan-random.geojson", R"({"type": "FeatureCollection", "features": [)" + features + "]}");
  o.simplify = *rc::gen::element(0.0, 0.0, 0.01, 1.0, 100.0);
  if (*rc::gen::arbitrary<bool>()) o.kind = "obstacle", o.default_terrain = "land";
  std::string yaml;
  try {
    yaml = maps::imported_map_yaml(maps::import_map(o), o.source);
  } catch (const maps::MapImportError&) {
    return;  // refused, with a message: allowed
  }
  try {
    io::load_scenario_text(yaml, "imported.yaml");
  } catch (const io::InputError& e) {
    for (const auto& d : e.diagnostics()) {
      if (d.severity != scenario::Severity::error) continue;
      const bool missing_section = d.message.find("missing key 'agent_types'") != std::string::npos ||
                                   d.message.find("missing key 'robots'") != std::string::npos;
      if (!missing_section) RC_FAIL(d.str() + "\n" + yaml.substr(0, 2000));
    }
  }
}

}  // namespace
}  // namespace itplan::test
