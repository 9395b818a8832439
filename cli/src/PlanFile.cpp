#include "PlanFile.hpp"

#include <itplan/io/ScenarioLoader.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace itplan::cli {

std::optional<std::string> read_plan_file(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::file_size(file, ec) > io::kMaxPlanBytes && !ec) {
    std::cerr << file << ":1:1: error: the plan is larger than " << (io::kMaxPlanBytes >> 20) << " MiB\n";
    return std::nullopt;
  }
  std::ifstream in(file, std::ios::binary);
  if (!in || std::filesystem::is_directory(file, ec)) {
    std::cerr << file << ":1:1: error: cannot read the plan\n";
    return std::nullopt;
  }
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace itplan::cli
