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

// Each diagnostic on standard error.
void print_diagnostics(const io::InputError& error);

// Prints the diagnostics, a verdict, and returns the bad-input exit status.
int report_bad_input(const io::InputError& error, const std::string& file);

// That placing `auto:` placements ran out of time, for `file`.
void report_placement_timeout(const std::string& file);

// Loads a scenario for a command and prints its warnings; on bad input prints
// the diagnostics and returns nothing (the exit status is then kBadInput).
std::optional<io::LoadedScenario> load_or_report(const std::string& file, const io::LoadOptions& options = {});

// A template that cannot be built, at its participant's line and column.
void report_template_error(const io::LoadedScenario& loaded, const templates::TemplateError& e);

}  // namespace itplan::cli
