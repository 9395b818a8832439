// plan.json compared as the same scenario and seed promise it: byte for byte
// apart from the timing figures in `stats` (the keys ending in "_s").
#pragma once

#include <nlohmann/json.hpp>

#include <iterator>

namespace itplan::test {

inline nlohmann::json untimed(nlohmann::json plan) {
  auto& stats = plan["stats"];
  for (auto it = stats.begin(); it != stats.end();) it = it.key().ends_with("_s") ? stats.erase(it) : std::next(it);
  return plan;
}

}  // namespace itplan::test
