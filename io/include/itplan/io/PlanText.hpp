// plan.json text read back (render, the viewer): parsed with its errors
// located, and refused when nested deeper than any plan.json is, before
// anything recurses over it (dumping a value 100,000 arrays deep overflows
// the stack).
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <utility>

namespace itplan::io {

// plan.json itself nests 6 levels; extra keys may add a few.
inline constexpr int kMaxPlanDepth = 64;

// Line and column (from 1) of a byte offset.
std::pair<int, int> line_column(const std::string& text, std::size_t offset);

// Throws io::InputError naming `file`, line and column.
nlohmann::json parse_plan_text(const std::string& text, const std::string& file);

// Where in `text` (JSON that parse_plan_text accepted) the value at a key
// path such as "schedule.events[3].to" begins: line and column, or those of
// the deepest part of the path that exists.
std::pair<int, int> locate_key_path(const std::string& text, const std::string& path);

// Throws io::InputError for the value at `path`, located in `text`.
[[noreturn]] void reject_at_path(const std::string& text, const std::string& file, const std::string& path,
                                 const std::string& message);

}  // namespace itplan::io
