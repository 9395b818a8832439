// Positions in map coordinates: points between a world's frames (wgs84,
// map, local) checked against the meridian arc computed here; ROS maps that
// keep their own frame (--keep-origin); the ROS map YAML's `mode` (trinary,
// scale, raw); water made from an occupancy grid; `itplan georef`.
#include "support/Command.hpp"
#include "support/Geodesy.hpp"
#include "support/MapFiles.hpp"

#include <itplan/core/Numbers.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/maps/Georef.hpp>
#include <itplan/maps/MapImport.hpp>

#include <gtest/gtest.h>

#include <fstream>

namespace itplan::test {
namespace {

// A world 4 km x 4 km whose (1000, 2000) is 75 W, 40 N (zone 18's central meridian).
geometry::Georef zone_18() {
  return {"EPSG:32618", {500000.0 - 1000.0, utm_northing_on_central_meridian(40.0) - 2000.0}};
}

TEST(Georef, LongitudeAndLatitudeBecomeTheWorldsMetresAndBack) {
  const auto local = maps::convert_points(zone_18(), maps::Frame::wgs84, maps::Frame::local, {{-75.0, 40.0}});
  ASSERT_EQ(local.size(), 1u);
  EXPECT_NEAR(local[0].x(), 1000.0, 0.01);
  EXPECT_NEAR(local[0].y(), 2000.0, 0.01);
  // A kilometre north along the meridian: the arc's length, to the centimetre.
  const auto north = maps::convert_points(zone_18(), maps::Frame::wgs84, maps::Frame::local, {{-75.0, 40.009}});
  EXPECT_NEAR(north[0].y() - local[0].y(),
              utm_northing_on_central_meridian(40.009) - utm_northing_on_central_meridian(40.0), 0.01);
  EXPECT_NEAR(north[0].x(), 1000.0, 0.01);
  const auto back = maps::convert_points(zone_18(), maps::Frame::local, maps::Frame::wgs84, local);
  EXPECT_NEAR(back[0].x(), -75.0, 1e-9);
  EXPECT_NEAR(back[0].y(), 40.0, 1e-9);
  // The map's own coordinates are the world's plus the origin, exactly.
  const auto map = maps::convert_points(zone_18(), maps::Frame::local, maps::Frame::map, {{12.5, -3.25}});
  EXPECT_EQ(map[0], geometry::Point2(12.5, -3.25) + zone_18().origin);
  EXPECT_EQ(maps::convert_points(zone_18(), maps::Frame::map, maps::Frame::local, map)[0],
            geometry::Point2(12.5, -3.25));
}

TEST(Georef, AWorldWithoutAPlaceOnTheEarthSaysWhy) {
  EXPECT_THROW(maps::convert_points(std::nullopt, maps::Frame::wgs84, maps::Frame::local, {{0, 0}}), maps::GeorefError);
  const geometry::Georef local{"local", {-1.0, -2.0}};
  try {
    maps::convert_points(local, maps::Frame::local, maps::Frame::wgs84, {{0, 0}});
    FAIL() << "a local CRS has no longitude and latitude";
  } catch (const maps::GeorefError& e) {
    EXPECT_NE(std::string(e.what()).find("the world's CRS is local"), std::string::npos) << e.what();
  }
  // A ROS map's frame needs no Earth: local and map differ by the origin.
  EXPECT_EQ(maps::convert_points(local, maps::Frame::map, maps::Frame::local, {{0, 0}})[0], geometry::Point2(1, 2));
}

// 40 x 40 cells of 0.1 m from (-1, -2) in the map's frame: a wall (0) round a free room (254).
std::string room_map(const std::string& name, const std::string& extra = "") {
  const auto value = [](int c, int r) {
    const bool outer = c >= 10 && c < 30 && r >= 10 && r < 30;
    const bool inner = c >= 12 && c < 28 && r >= 12 && r < 28;
    return outer && !inner ? 0 : 254;
  };
  const std::string image = pgm(name + ".pgm", 40, 40, value);
  return write_temp(name + ".yaml", "image: " + fs::path(image).filename().string() +
                                        "\nresolution: 0.1\norigin: [-1.0, -2.0, 0.0]\n" + extra);
}

TEST(Georef, ARosMapKeepsItsOwnFrameWhenAsked) {
  maps::MapImportOptions o;
  o.source = room_map("itplan-keep-origin");
  o.keep_origin = true;
  const maps::ImportedMap kept = maps::import_map(o);
  EXPECT_EQ(kept.world.bounds.xmin, -1.0);
  EXPECT_EQ(kept.world.bounds.ymin, -2.0);
  EXPECT_EQ(kept.world.bounds.xmax, 3.0);
  EXPECT_EQ(kept.world.bounds.ymax, 2.0);
  EXPECT_EQ(kept.world.georef->origin, geometry::Point2(0, 0));
  // The wall's cell (11, 20) is at the same place of the map's frame either way.
  o.keep_origin = false;
  const maps::ImportedMap shifted = maps::import_map(o);
  const geometry::Point2 in_map(-1.0 + 11.5 * 0.1, -2.0 + 4.0 - 20.5 * 0.1);
  EXPECT_TRUE(in_obstacle(kept.world, in_map));
  EXPECT_TRUE(in_obstacle(shifted.world, in_map - shifted.world.georef->origin));
  EXPECT_FALSE(in_obstacle(kept.world, in_map + geometry::Point2(0.9, 0)));  // inside the room
  // The file written loads as it is.
  const std::string text = maps::imported_map_yaml(kept, o.source);
  EXPECT_NE(text.find("bounds: [-1, -2, 3, 2]"), std::string::npos) << text;
}

TEST(Georef, KeepingAUtmMapsOwnCoordinatesIsRefusedSayingWhy) {
  const std::string file = write_temp(
      "itplan-keep-utm.geojson",
      R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {}, "geometry": )"
      R"({"type": "Polygon", "coordinates": [[[-75.005, 39.995], [-74.995, 39.995], [-74.995, 40.005], [-75.005, 39.995]]]}}]})");
  maps::MapImportOptions o;
  o.source = file;
  o.keep_origin = true;
  try {
    maps::import_map(o);
    FAIL() << "UTM northings of 4,400 km do not fit a world";
  } catch (const maps::MapImportError& e) {
    EXPECT_NE(std::string(e.what()).find("--keep-origin: the map reaches"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("without --keep-origin it is shifted"), std::string::npos) << e.what();
  }
}

// Cells of 0, 50, 100 and 255 in a row, as `raw` takes them: occupancy in percent, 255 unknown.
std::string raw_map(const std::string& name, const std::string& mode) {
  const auto value = [](int c, int) { return std::array<int, 4>{0, 50, 100, 255}[c / 10]; };
  const std::string image = pgm(name + ".pgm", 40, 10, value);
  return write_temp(name + ".yaml", "image: " + fs::path(image).filename().string() +
                                        "\nresolution: 1\norigin: [0, 0, 0]\nmode: " + mode + "\n");
}

TEST(Georef, TheRosModeSaysHowACellsValueIsRead) {
  maps::MapImportOptions o;
  o.classes = {{"free", "water"}, {"occupied", "land"}, {"unknown", "obstacle"}};
  o.default_terrain = "land";
  const auto kinds = [&](const std::string& mode) {
    o.source = raw_map("itplan-mode-" + mode, mode);
    const maps::ImportedMap m = maps::import_map(o);
    std::string out;
    for (const double x : {5.0, 15.0, 25.0, 35.0})
      out += (in_obstacle(m.world, {x, 5.0}) ? std::string("obstacle") : m.world.kind_at({x, 5.0})) + " ";
    return out;
  };
  // raw: 0 % free (water), 50 % between the thresholds (unknown), 100 % occupied (land), 255 unknown.
  EXPECT_EQ(kinds("raw"), "water obstacle land obstacle ");
  // trinary (and scale, without an alpha channel): a dark cell is occupied, a white one free.
  EXPECT_EQ(kinds("trinary"), "land land obstacle water ");
  EXPECT_EQ(kinds("scale"), "land land obstacle water ");
}

TEST(Georef, AnUnknownRosModeIsAnErrorAtItsLine) {
  const std::string yaml = raw_map("itplan-mode-bad", "fancy");
  maps::MapImportOptions o;
  o.source = yaml;
  try {
    maps::import_map(o);
    FAIL() << "mode: fancy is not map_server's";
  } catch (const maps::MapImportError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.column(), 7);
    EXPECT_NE(std::string(e.what()).find("'mode': expected trinary, scale or raw, found 'fancy'"), std::string::npos)
        << e.what();
  }
}

TEST(GeorefCli, PointsGoFromLongitudeAndLatitudeToTheWorldAndBack) {
  const geometry::Georef g = zone_18();
  const std::string world =
      write_temp("itplan-georef-world.yaml",
                 "version: 1\nname: zone\nworld:\n  bounds: [0, 0, 4000, 4000]\n"
                 "  default_terrain: water\n  georef: {crs: \"EPSG:32618\", origin: [" +
                     core::exact_text(g.origin.x()) + ", " + core::exact_text(g.origin.y()) + "]}\n");
  const CommandRun r = itplan("georef " + world + " -- -75,40 -75,40.009");
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  double x0, y0, x1, y1;
  lines >> x0 >> y0 >> x1 >> y1;
  EXPECT_NEAR(x0, 1000.0, 0.01);
  EXPECT_NEAR(y0, 2000.0, 0.01);
  EXPECT_NEAR(y1 - y0, utm_northing_on_central_meridian(40.009) - utm_northing_on_central_meridian(40.0), 0.01);
  // Back, from standard input, one "X Y" a line.
  const CommandRun back = itplan("georef " + world + " --from local --to wgs84 < " +
                                 write_temp("itplan-georef-points.txt", "1000 2000\n\n# a comment\n"));
  ASSERT_EQ(back.status, 0) << back.err;
  double lon = 0, lat = 0;
  std::istringstream(back.out) >> lon >> lat;
  EXPECT_NEAR(lon, -75.0, 1e-7);  // a centimetre: the series above is good to the millimetre
  EXPECT_NEAR(lat, 40.0, 1e-7);
  EXPECT_EQ(std::count(back.out.begin(), back.out.end(), '\n'), 1) << back.out;  // blanks and comments skipped
  // The map's own coordinates: the world's plus the origin.
  const CommandRun map = itplan("georef " + world + " --from local --to map 0,0");
  EXPECT_EQ(map.out, core::fixed_text(g.origin.x(), 3) + " " + core::fixed_text(g.origin.y(), 3) + "\n");
  const CommandRun bad = itplan("georef " + world + " 1,2,3");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("POINT 1: expected a point X,Y or 'X Y', found '1,2,3'"), std::string::npos) << bad.err;
  const CommandRun no_georef = itplan("georef " +
                                      write_temp("itplan-georef-none.yaml",
                                                 "version: 1\nworld:\n  bounds: [0, 0, 10, 10]\n"
                                                 "  default_terrain: land\n") +
                                      " 1,2");
  EXPECT_EQ(no_georef.status, 2);
  EXPECT_NE(no_georef.err.find("the world has no world.georef"), std::string::npos) << no_georef.err;
}

TEST(GeorefCli, TheDesignDocsExampleGivesWhatItShows) {
  std::ifstream in(std::string(source_dir()) + "/docs/design.md");
  std::string line, command, shown;
  while (std::getline(in, line) && shown.empty()) {
    if (line.starts_with("itplan georef examples/"))
      command = line.substr(0, line.find("   #"));
    else if (!command.empty() && line.starts_with("# "))
      shown = line.substr(2);
  }
  ASSERT_FALSE(command.empty()) << "docs/design.md shows no itplan georef";
  std::string args = command.substr(std::string("itplan ").size());
  args.replace(args.find("examples/"), std::string("examples/").size(), kExamples);
  const CommandRun r = itplan(args);
  ASSERT_EQ(r.status, 0) << r.err;
  double x = 0, y = 0, shown_x = 0, shown_y = 0;
  std::istringstream(r.out) >> x >> y;
  std::istringstream(shown) >> shown_x >> shown_y;
  EXPECT_NEAR(x, shown_x, 0.01) << command << " printed " << r.out;
  EXPECT_NEAR(y, shown_y, 0.01) << command << " printed " << r.out;
}

}  // namespace
}  // namespace itplan::test
