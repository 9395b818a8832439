// libFuzzer target over scenario loading and validation: any input must either
// load or be rejected with located diagnostics; anything else (a crash, a
// sanitizer report, another exception, a hang) is a finding.
#include <itplan/io/ScenarioLoader.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string_view>

namespace {
// Says which property failed before the finding is written, for the CI log.
[[noreturn]] void fail(const char* why) {
  std::fprintf(stderr, "fuzz_scenario: %s\n", why);
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto loaded = itplan::io::load_scenario_text(text, "fuzz.yaml");
    // A scenario that loads must have a usable free space per agent type.
    if (loaded.free_spaces.size() != loaded.scenario.agent_types.size()) fail("loaded without a free space per type");
    for (const auto& robot : loaded.scenario.robots) {
      for (const auto& space : loaded.free_spaces)
        if (space.agent_type().name == robot.type && !space.is_valid(robot.start))
          fail("loaded with a robot whose start is not valid");
    }
  } catch (const itplan::io::InputError& e) {
    for (const auto& d : e.diagnostics())
      if (d.line < 1 || d.column < 1 || d.message.empty()) fail("a diagnostic without line, column or message");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_scenario: an exception other than io::InputError: %s\n", e.what());
    std::abort();
  }
  return 0;
}
