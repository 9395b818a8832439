// Plan.execute: a plan executed under faults from Python, as `itplan
// execute` does (docs/formats.md section 11).
#pragma once

#include "Planning.hpp"

#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>

namespace itplan::python {

// Faults as the command line writes them ("RATE:MIN:MAX", "ROBOT@T[:DURATION]",
// "PLACEMENT@T1:T2") or as tuples ((rate, min, max), (robot, t[, duration]),
// (placement, t1, t2)). Returns {"summary": summary.json, "history":
// plan.json of the executed history, "faults": [{robot, kind, start, end,
// where}]}; ValueError, naming the fault, for a bad one or an unknown policy.
pybind11::dict execute_planned(const PlannedScenario& planned, const pybind11::object& delays,
                               const pybind11::list& breakdowns, const pybind11::list& closures,
                               const std::string& policy, std::optional<std::uint64_t> seed);

}  // namespace itplan::python
