// Outputs written where the user said without harm to what is there
// (io/OutputFile.hpp): devices and FIFOs in place, links to their targets,
// failures whole, nothing renamed over what is not a regular file.
#include <itplan/Error.hpp>
#include <itplan/io/OutputFile.hpp>
#include <itplan/io/PlanWriter.hpp>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

namespace itplan::io {
namespace {

namespace fs = std::filesystem;

// The folders made here, removed when the test program ends.
struct MadeFolders {
  std::vector<fs::path> folders;
  ~MadeFolders() {
    std::error_code ignored;
    for (const fs::path& dir : folders) fs::remove_all(dir, ignored);
  }
};

fs::path fresh_folder(const std::string& name) {
  static MadeFolders made;
  const fs::path dir = fs::temp_directory_path() / ("itplan-output-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  made.folders.push_back(dir);
  return dir;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(OutputFile, ARegularFileIsReplacedWholeAndNoPartialStays) {
  const fs::path dir = fresh_folder("regular");
  write_file_atomically(dir / "a.json", "first");
  write_file_atomically(dir / "a.json", "second");
  EXPECT_EQ(read(dir / "a.json"), "second");
  EXPECT_FALSE(fs::exists(dir / "a.json.partial"));
}

TEST(OutputFile, DevicesAreWrittenInPlaceAndStayDevices) {
  write_file_atomically("/dev/null", "nothing to see");
  EXPECT_TRUE(fs::is_character_file(fs::symlink_status("/dev/null")));
  EXPECT_FALSE(fs::exists("/dev/null.partial"));
  // A full device is a failure, not a success.
  if (fs::exists("/dev/full")) {
    EXPECT_THROW(write_file_atomically("/dev/full", std::string(1 << 20, 'x')), OutputError);
    EXPECT_TRUE(fs::is_character_file(fs::symlink_status("/dev/full")));
  }
}

TEST(OutputFile, AFifoIsWrittenToItsReaderOrRefusedWithoutOne) {
  const fs::path dir = fresh_folder("fifo");
  const fs::path fifo = dir / "pipe";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  try {
    write_file_atomically(fifo, "nobody reads");
    ADD_FAILURE() << "a FIFO without a reader was taken";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("no process reads"), std::string::npos) << e.what();
  }
  std::string got;
  std::thread reader([&] { got = read(fifo); });
  // The reader opens first; then the writer finds it.
  for (int i = 0; i < 200; ++i) {
    try {
      write_file_atomically(fifo, "through the pipe");
      break;
    } catch (const OutputError&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  reader.join();
  EXPECT_EQ(got, "through the pipe");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
  EXPECT_FALSE(fs::exists(dir / "pipe.partial"));
}

TEST(OutputFile, ALinkIsFollowedToItsTargetAndStaysALink) {
  const fs::path dir = fresh_folder("link");
  write_file_atomically(dir / "target.json", "old");
  fs::create_symlink(dir / "target.json", dir / "link.json");
  write_file_atomically(dir / "link.json", "new");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "link.json")));
  EXPECT_EQ(read(dir / "target.json"), "new");
  fs::create_symlink(dir / "nowhere.json", dir / "dangling.json");
  EXPECT_THROW(write_file_atomically(dir / "dangling.json", "x"), OutputError);
  EXPECT_FALSE(fs::exists(dir / "nowhere.json"));
}

TEST(OutputFile, APartialPlantedAsALinkIsNeverFollowed) {
  const fs::path dir = fresh_folder("planted");
  write_file_atomically(dir / "precious", "keep me");
  fs::create_symlink(dir / "precious", dir / "out.json.partial");
  write_file_atomically(dir / "out.json", "the output");
  EXPECT_EQ(read(dir / "precious"), "keep me");
  EXPECT_EQ(read(dir / "out.json"), "the output");
}

TEST(OutputFile, APartialFileThatIsNotCommittedGoesAndTheOldFileStays) {
  // What a writer that makes its file itself (GDAL) goes through.
  const fs::path dir = fresh_folder("partial-file");
  write_file_atomically(dir / "plan.gpkg", "the old one");
  fs::create_symlink(dir / "plan.gpkg", dir / "plan.gpkg.partial");  // planted: removed, never followed
  try {
    PartialFile file(dir / "plan.gpkg", output_place(dir / "plan.gpkg"));
    EXPECT_FALSE(fs::exists(fs::symlink_status(file.partial())));
    std::ofstream(file.partial()) << "half";
    throw std::runtime_error("the writer failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read(dir / "plan.gpkg"), "the old one");
  EXPECT_FALSE(fs::exists(fs::symlink_status(dir / "plan.gpkg.partial")));
  {
    PartialFile file(dir / "plan.gpkg", output_place(dir / "plan.gpkg"));
    std::ofstream(file.partial()) << "the new one";
    file.commit();
  }
  EXPECT_EQ(read(dir / "plan.gpkg"), "the new one");
  EXPECT_FALSE(fs::exists(dir / "plan.gpkg.partial"));
  // A commit that cannot rename names the path the user gave.
  PartialFile lost(dir / "gone.gpkg", output_place(dir / "gone.gpkg"));
  try {
    lost.commit();  // nothing was written to its .partial
    FAIL() << "a missing .partial was committed";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("gone.gpkg"), std::string::npos) << e.what();
  }
}

TEST(OutputFile, FoldersAndBlockDevicesAreRefused) {
  const fs::path dir = fresh_folder("refused");
  EXPECT_THROW(write_file_atomically(dir, "x"), OutputError);
  EXPECT_THROW(output_place(""), OutputError);
  EXPECT_EQ(output_place(dir / "new.json").kind, OutputKind::file);
  EXPECT_EQ(output_place("/dev/null").kind, OutputKind::stream);
}

TEST(OutputFile, AWriterThatThrowsLeavesNothing) {
  const fs::path dir = fresh_folder("throws");
  EXPECT_THROW(write_output(dir / "a.mcap",
                            [](std::ostream& out) {
                              out << "half";
                              throw std::runtime_error("events out of order");
                            }),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "a.mcap"));
  EXPECT_FALSE(fs::exists(dir / "a.mcap.partial"));
}

}  // namespace
}  // namespace itplan::io
