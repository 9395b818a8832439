// libFuzzer target over `itplan simulate --arrivals` files (and the service's
// POST /tasks objects, which the same reader takes): any input must either
// give tasks or be rejected with located diagnostics; anything else is a finding.
#include <itplan/io/Arrivals.hpp>
#include <itplan/io/ScenarioLoader.hpp>

#include <cstdint>
#include <cstdlib>
#include <string>

namespace {

const char* const kScenario = R"(version: 1
name: yard
world: {bounds: [0, 0, 100, 60], default_terrain: land}
agent_types:
  cart: {terrain: [land], footprint: {box: [2.0, 1.0]}, speed: 1.5}
robots:
  - {name: a, type: cart, start: [10, 30, 0]}
tasks: []
)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const itplan::io::LoadedScenario loaded = itplan::io::load_scenario_text(kScenario, "yard.yaml");
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto tasks = itplan::io::read_arrivals_text(text, "fuzz.jsonl", loaded.scenario);
    if (tasks.empty()) std::abort();  // a file without tasks is an error, never an empty stream
    for (std::size_t i = 1; i < tasks.size(); ++i)
      if (tasks[i].release < tasks[i - 1].release) std::abort();
    // What is accepted is written back as it was read.
    if (itplan::io::read_arrivals_text(itplan::io::arrivals_jsonl(tasks), "again.jsonl", loaded.scenario).size() !=
        tasks.size())
      std::abort();
  } catch (const itplan::io::InputError& e) {
    if (e.diagnostics().empty()) std::abort();
    for (const auto& d : e.diagnostics())
      if (d.line < 1 || d.column < 1 || d.message.empty()) std::abort();
  }
  return 0;
}
