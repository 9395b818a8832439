#include "BadInput.hpp"

#include "ExitStatus.hpp"

#include <iostream>

namespace itplan::cli {

void print_diagnostics(const io::InputError& error) {
  for (const auto& d : error.diagnostics()) std::cerr << d.str() << '\n';
}

void report_placement_timeout(const std::string& file) {
  std::cerr << file << ": the time limit ran out while placing templates\n";
}

int report_bad_input(const io::InputError& error, const std::string& file) {
  std::size_t errors = 0;
  for (const auto& d : error.diagnostics()) {
    std::cerr << d.str() << '\n';
    errors += d.severity == scenario::Severity::error;
  }
  std::cout << file << ": invalid, " << errors << (errors == 1 ? " error" : " errors") << '\n';
  return kBadInput;
}

std::optional<io::LoadedScenario> load_or_report(const std::string& file, const io::LoadOptions& options) {
  try {
    io::LoadedScenario loaded = io::load_scenario_file(file, options);
    for (const auto& w : loaded.warnings) std::cerr << w.str() << '\n';
    return loaded;
  } catch (const io::InputError& e) {
    report_bad_input(e, file);
    return std::nullopt;
  }
}

void report_template_error(const io::LoadedScenario& loaded, const templates::TemplateError& e) {
  std::cerr << io::template_diagnostic(loaded, e).str() << '\n';
}

}  // namespace itplan::cli
