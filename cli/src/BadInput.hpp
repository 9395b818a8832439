// How every command reports a rejected input: each diagnostic on standard
// error, a one-line verdict on standard output.
#pragma once

#include <itplan/io/Diagnostic.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/io/TemplateDiagnostic.hpp>
#include <itplan/planner/Planner.hpp>

#include <optional>
#include <string>

namespace itplan::cli {

// Prints the diagnostics and returns the bad-input exit status.
int report_bad_input(const io::InputError& error, const std::string& file);

// Loads a scenario for a command and prints its warnings; on bad input prints
// the diagnostics and returns nothing (the exit status is then kBadInput).
std::optional<io::LoadedScenario> load_or_report(const std::string& file);

// A template that cannot be built, at its participant's line and column.
void report_template_error(const io::LoadedScenario& loaded, const templates::TemplateError& e);

}  // namespace itplan::cli
