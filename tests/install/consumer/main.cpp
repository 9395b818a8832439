// Loads a scenario through the installed package and prints a line about it.
#include <itplan/io/ScenarioLoader.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const auto loaded = itplan::io::load_scenario_file(argv[1]);
  const auto* boat = loaded.scenario.find_agent_type("boat");
  std::printf("%s: %zu agent types, boat free area %.1f\n", loaded.scenario.name.c_str(),
              loaded.scenario.agent_types.size(), boat ? loaded.free_spaces.at(1).area() : 0.0);
  return 0;
}
