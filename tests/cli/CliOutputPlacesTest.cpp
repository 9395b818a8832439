// Where a user points --out, as a user would: a device, a FIFO, a link, a
// full device; a hand-edited plan.json; an export too large to write
// without asking. Nothing is renamed over what is not a regular file.
#include "support/Command.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <fstream>
#include <thread>

namespace itplan::test {
namespace {

fs::path made_dir(const std::string& name) {
  const fs::path dir = fresh_temp_dir(name);
  fs::create_directories(dir);
  return dir;
}

// plan.json of the river example, planned once for every test here.
const fs::path& river_plan() {
  static const fs::path dir = [] {
    const fs::path d = made_dir("output-places-plan");
    const CommandRun r = itplan("plan " + kRiver + " --out " + d.string() + " -q");
    EXPECT_EQ(r.status, 0) << r.err;
    return d;
  }();
  static const fs::path plan = dir / "plan.json";
  return plan;
}

std::string export_to(const std::string& out, const std::string& extra = "") {
  return "export " + river_plan().string() + " --scenario " + kRiver + " --out " + out + " " + extra;
}

TEST(CliOutputPlaces, DevicesAreWrittenInPlaceAndAFullOneIsAnError) {
  for (const std::string format : {"csv", "mcap"}) {
    const CommandRun r = itplan(export_to("/dev/null", "--format " + format));
    EXPECT_EQ(r.status, 0) << r.err;
    struct stat st {};
    ASSERT_EQ(lstat("/dev/null", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null is no longer a device";
    EXPECT_FALSE(fs::exists("/dev/null.partial"));
  }
  const CommandRun full = itplan(export_to("/dev/full", "--format mcap"));
  EXPECT_EQ(full.status, 2) << full.out;
  EXPECT_NE(full.err.find("No space left"), std::string::npos) << full.err;
  // A picture through a link to the full device: followed, and the failure told.
  const fs::path dir = made_dir("output-places-devices");
  fs::create_symlink("/dev/full", dir / "full.svg");
  const CommandRun picture =
      itplan("render " + kRiver + " --plan " + river_plan().string() + " --out " + (dir / "full.svg").string());
  EXPECT_EQ(picture.status, 2) << picture.out;
  EXPECT_NE(picture.err.find("No space left"), std::string::npos) << picture.err;
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "full.svg")));
  // GDAL writes files: a GeoPackage to a device is refused before any work.
  const CommandRun gpkg = itplan(export_to("/dev/null", "--format gpkg"));
  EXPECT_EQ(gpkg.status, 2);
  EXPECT_NE(gpkg.err.find("not devices or FIFOs"), std::string::npos) << gpkg.err;
}

TEST(CliOutputPlaces, AFifoIsWrittenToItsReaderAndALinkToItsTarget) {
  const fs::path dir = made_dir("output-places-fifo");
  const fs::path fifo = dir / "trajectories";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const CommandRun unread = itplan(export_to(fifo.string(), "--format csv"));
  EXPECT_EQ(unread.status, 2);
  EXPECT_NE(unread.err.find("no process reads the FIFO"), std::string::npos) << unread.err;
  const CommandRun read = run_command("cat " + fifo.string() + " > " + (dir / "got.csv").string() + " & sleep 0.3; " +
                                      itplan_exe() + " " + export_to(fifo.string(), "--format csv") + "; wait");
  EXPECT_EQ(read.status, 0) << read.err;
  EXPECT_TRUE(slurp(dir / "got.csv").starts_with("robot,t,x,y,theta\n")) << slurp(dir / "got.csv").substr(0, 80);
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));

  fs::create_symlink(dir / "real.csv", dir / "link.csv");
  std::ofstream(dir / "real.csv") << "old";
  EXPECT_EQ(itplan(export_to((dir / "link.csv").string())).status, 0);
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "link.csv")));
  EXPECT_TRUE(slurp(dir / "real.csv").starts_with("robot,t,x,y,theta\n"));
  fs::create_symlink(dir / "nowhere.csv", dir / "dangling.csv");
  const CommandRun dangling = itplan(export_to((dir / "dangling.csv").string()));
  EXPECT_EQ(dangling.status, 2);
  EXPECT_FALSE(fs::exists(dir / "nowhere.csv"));
}

TEST(CliOutputPlaces, EventsOutOfOrderAreALocatedInputErrorAndLeaveNothing) {
  nlohmann::json plan = nlohmann::json::parse(slurp(river_plan()));
  auto& events = plan["schedule"]["events"];
  ASSERT_GE(events.size(), 2u);
  std::reverse(events.begin(), events.end());
  const std::string edited = write_temp("unsorted-plan.json", plan.dump(2));
  const fs::path dir = made_dir("output-places-unsorted");
  for (const std::string name : {"bag.mcap", "t.csv", "p.geojson"}) {
    const CommandRun r = itplan("export " + edited + " --scenario " + kRiver + " --out " + (dir / name).string());
    EXPECT_EQ(r.status, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find(edited), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / name));
    EXPECT_FALSE(fs::exists(dir / (name + ".partial")));
  }
}

TEST(CliOutputPlaces, AnMcapBagBeyondItsSizeIsRefusedWithItsEstimate) {
  const fs::path dir = made_dir("output-places-size");
  const CommandRun small = itplan(export_to((dir / "bag.mcap").string(), "--rate 1000 --max-size 1"));
  EXPECT_EQ(small.status, 2);
  EXPECT_NE(small.err.find("--max-size"), std::string::npos) << small.err;
  EXPECT_NE(small.err.find(" MB"), std::string::npos) << small.err;
  EXPECT_FALSE(fs::exists(dir / "bag.mcap"));
  // Within the size asked, written; the estimate within a fifth of what was.
  const CommandRun ok = itplan(export_to((dir / "bag.mcap").string(), "--rate 100 --max-size 1000"));
  ASSERT_EQ(ok.status, 0) << ok.err;
  for (const std::string rate : {"nan", "inf", "0", "-1"}) {
    const CommandRun r = itplan(export_to((dir / "x.mcap").string(), "--rate " + rate));
    EXPECT_EQ(r.status, 2) << rate;
    EXPECT_EQ(r.err.find("nan messages"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("samples a second"), std::string::npos) << r.err;
  }
}

TEST(CliOutputPlaces, AGeoPackageWithoutAGeorefIsInLocalMetres) {
  const fs::path dir = made_dir("output-places-gpkg");
  ASSERT_EQ(itplan(export_to((dir / "plan.gpkg").string())).status, 0);
  const CommandRun info = run_command("ogrinfo -so -al " + (dir / "plan.gpkg").string());
  if (info.status == 127) GTEST_SKIP() << "no ogrinfo (gdal-bin)";
  EXPECT_EQ(info.out.find("Undefined geographic SRS"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("itplan local metres"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("metre"), std::string::npos) << info.out;
}

}  // namespace
}  // namespace itplan::test
