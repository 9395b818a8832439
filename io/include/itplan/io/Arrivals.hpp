// Payloads arriving over time (docs/formats.md section 9): `--arrivals`
// files, one JSON object a line, {"name":..., "start":[x,y], "goal":[x,y],
// "radius":1.0, "release":T}, releases non-decreasing; the planning
// service's POST /tasks bodies take the same objects.
#pragma once

#include <itplan/io/Diagnostic.hpp>
#include <itplan/scenario/Scenario.hpp>

#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace itplan::io {

// A task object that is not one: the field and what was expected.
struct ArrivalError : std::runtime_error {
  ArrivalError(std::string field_name, std::string what_was_expected)
      : std::runtime_error(field_name.empty() ? what_was_expected : field_name + ": " + what_was_expected),
        field(std::move(field_name)),
        message(std::move(what_was_expected)) {}
  std::string field;  // e.g. "start", or "" for the object itself
  std::string message;
};

// One task from its JSON object; `release` may be left out when
// `default_release` is given. Throws ArrivalError.
scenario::Task arrival_from_json(const nlohmann::json& object, std::optional<double> default_release = std::nullopt);

// Every line of an arrivals file, checked against the scenario's rules for
// tasks (names of their own, points in the bounds). Throws InputError with
// each problem at FILE:LINE:COLUMN.
std::vector<scenario::Task> read_arrivals_text(const std::string& text, const std::string& file,
                                               const scenario::Scenario& scenario);
std::vector<scenario::Task> read_arrivals_file(const std::string& path, const scenario::Scenario& scenario);

// The tasks as an arrivals file (what read_arrivals_text reads back).
std::string arrivals_jsonl(const std::vector<scenario::Task>& tasks);

}  // namespace itplan::io
