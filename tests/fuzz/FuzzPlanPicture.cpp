// libFuzzer target over reading plan.json for a picture (itplan render
// --plan) and for an export (itplan export, as CSV): any input must either
// be drawn and written or be rejected with a located diagnostic; anything
// else is a finding.
#include <itplan/export/Csv.hpp>
#include <itplan/io/PlanRecord.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/render/Picture.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace {

// The river example, small enough to draw fast.
const char* const kScenario = R"(version: 1
name: river
world:
  bounds: [0, 0, 100, 60]
  default_terrain: land
  terrain:
    - {kind: water, polygon: [[45, 0], [55, 0], [55, 60], [45, 60]]}
agent_types:
  truck: {terrain: [land], footprint: {box: [2.0, 1.0]}, speed: 1.5}
  boat: {terrain: [water], footprint: {box: [3.0, 1.2]}, speed: 2.0}
robots:
  - {name: truck1, type: truck, start: [10, 30, 0]}
  - {name: truck2, type: truck, start: [90, 30, 3.14159]}
  - {name: boat1, type: boat, start: [50, 50, 1.5708]}
templates:
  dock:
    handoff_cost: 4.0
    participants:
      - {type: truck, start: [-8, 0, 0], goal: [-1.8, 0, 0]}
      - {type: boat, start: [8, 0, 3.14159], goal: [2.0, 0, 3.14159]}
placements:
  - {template: dock, pose: [45, 30, 0]}
  - {template: dock, pose: [55, 30, 3.14159]}
tasks:
  - {name: package, start: [5, 30], goal: [95, 30], radius: 1.0}
)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const itplan::io::LoadedScenario loaded = itplan::io::load_scenario_text(kScenario, "river.yaml");
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // As `export` reads it: every sample that is read is written.
    const itplan::io::PlanRecord record = itplan::io::read_plan_record(loaded.scenario, text, "fuzz.json");
    std::size_t samples = 0;
    for (const auto& r : record.robots) samples += r.trajectory.size();
    const std::string csv = itplan::exports::trajectories_csv(record);
    if (static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')) < samples + 1) std::abort();
  } catch (const itplan::io::InputError& e) {
    for (const auto& d : e.diagnostics())
      if (d.line < 1 || d.column < 1 || d.message.empty()) std::abort();
  }
  try {
    // As `render` reads it: the plan's placements first, then its legs.
    std::string note;
    const itplan::scenario::Scenario scenario =
        itplan::render::with_plan_placements(loaded.scenario, text, "fuzz.json", note);
    const auto drawing = itplan::render::drawing_from_plan_json(scenario, text, "fuzz.json");
    if (itplan::render::map_svg(scenario, drawing).find("</svg>") == std::string::npos) std::abort();
  } catch (const itplan::io::InputError& e) {
    for (const auto& d : e.diagnostics())
      if (d.line < 1 || d.column < 1 || d.message.empty()) std::abort();
  }
  return 0;
}
