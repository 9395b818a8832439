// libFuzzer target over import-map's readers of text: a GeoJSON file and a
// ROS map_server YAML (with a small image beside it), chosen by the input's
// first byte. Any input must be imported into a world the scenario loader
// accepts, or refused with a message (MapImportError), or stopped by the
// time limit; anything else (a crash, a sanitizer report, another
// exception, a hang, a world the loader refuses) is a finding.
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/maps/MapImport.hpp>

#include <unistd.h>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

[[noreturn]] void fail(const std::string& why) {
  std::fprintf(stderr, "fuzz_map_import: %s\n", why.c_str());
  std::abort();
}

const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("itplan-fuzz-map-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    // Gone when the fuzzer exits.
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(
          std::filesystem::temp_directory_path() / ("itplan-fuzz-map-" + std::to_string(::getpid())), ignored);
    });
    // A 4 x 4 room for ROS maps to name: walls black, the inside white.
    std::string pgm = "P5\n4 4\n255\n";
    for (int i = 0; i < 16; ++i) pgm += static_cast<char>(i / 4 % 3 == 0 || i % 4 % 3 == 0 ? 0 : 255);
    std::ofstream(d / "room.pgm", std::ios::binary) << pgm;
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool ros = data[0] % 2 == 1;
  const std::filesystem::path file = scratch() / (ros ? "map.yaml" : "map.geojson");
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  itplan::maps::MapImportOptions o;
  o.source = file.string();
  o.stop = itplan::core::StopCondition::after(2.0);
  if (data[0] & 2) o.simplify = 0.5;
  if (data[0] & 4) o.kind = "obstacle", o.default_terrain = "land";
  std::string yaml;
  try {
    yaml = itplan::maps::imported_map_yaml(itplan::maps::import_map(o), o.source);
  } catch (const itplan::maps::MapImportError& e) {
    if (e.message().empty()) fail("a refusal without a message");
    return 0;
  } catch (const itplan::maps::MapImportStopped&) {
    return 0;
  } catch (const std::exception& e) {
    fail(std::string("an exception other than MapImportError: ") + e.what());
  }
  try {
    itplan::io::load_scenario_text(yaml, "imported.yaml");
  } catch (const itplan::io::InputError& e) {
    for (const auto& d : e.diagnostics())
      if (d.severity == itplan::scenario::Severity::error &&
          d.message.find("missing key 'agent_types'") == std::string::npos &&
          d.message.find("missing key 'robots'") == std::string::npos)
        fail("imported a world the loader refuses: " + d.str());
  }
  return 0;
}
