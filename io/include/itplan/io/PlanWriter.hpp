// plan.json (FORMATS.md section 2) and roadmap.graphml (section 3).
// Paper: Section IV-E/F results (task flow, subtasks) and the combined roadmap of IV-D, as files.
#pragma once

#include <itplan/search/ItPlanner.hpp>
#include <itplan/search/Scenario.hpp>

#include <cstdint>
#include <filesystem>
#include <string>

namespace itplan::io {

// The plan as JSON text. The same scenario and seed give the same text, apart
// from the timing figures in "stats".
std::string plan_json(const search::Scenario& scenario, const search::PlanResult& result, std::uint64_t seed);

// The combined roadmap the final searches ran on (edges found invalid or
// forbidden left out), as GraphML written through Boost.Graph's dynamic properties.
std::string roadmap_graphml(const search::Scenario& scenario, const search::ItPlanner& planner, std::uint64_t seed);

// Writes through a temporary file and a rename, so that a reader never sees half a file.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace itplan::io
