// plan.json read for a command (render, export): refused, at 1:1, when it is
// larger than any plan.json (io::kMaxPlanBytes) or cannot be read.
#pragma once

#include <optional>
#include <string>

namespace itplan::cli {

// The file's text; none after printing why not.
std::optional<std::string> read_plan_file(const std::string& file);

}  // namespace itplan::cli
