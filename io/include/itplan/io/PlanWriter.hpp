// plan.json (docs/formats.md section 2) and roadmap.graphml (section 3).
// Paper: Section IV-E/F results (task flow, subtasks) and the combined roadmap of IV-D, as files.
#pragma once

#include <itplan/graph/Roadmap.hpp>
#include <itplan/planner/PlanResult.hpp>
#include <itplan/scenario/Scenario.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace itplan::io {

// The plan as JSON text. The same scenario and seed give the same text, apart
// from the timing figures in "stats".
std::string plan_json(const scenario::Scenario& scenario, const planner::PlanResult& result, std::uint64_t seed);

// A combined roadmap as the final searches saw it (edges found invalid or
// forbidden left out), as GraphML written through Boost.Graph's dynamic
// properties. Task vertices are named after `tasks` (the query's,
// PlanResult::queried); layers, templates and the graph after the scenario;
// `robot_starts` (Planner::robot_starts, one per robot) get the robot's name.
std::string roadmap_graphml(const scenario::Scenario& scenario, const graph::Roadmap& roadmap,
                            const std::vector<scenario::Task>& tasks, std::uint64_t seed,
                            const std::vector<graph::VertexId>& robot_starts = {});

// `text` compressed as a gzip file (RFC 1952), for roadmap.graphml.gz.
std::string gzip(const std::string& text);

// Writes through a temporary file (PATH.partial) and a rename, so that a
// reader never sees half a file; a device or FIFO is written in place
// (io/OutputFile.hpp). On any failure (a full disk, a folder where the file
// goes, an empty path) the temporary is removed and OutputError says why,
// naming `path`.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace itplan::io
