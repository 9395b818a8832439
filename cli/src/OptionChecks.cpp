#include "OptionChecks.hpp"

#include <itplan/core/Numbers.hpp>
#include <itplan/run/Simulation.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include <charconv>
#include <cstdint>
#include <string>

namespace itplan::cli {

CLI::Validator seed_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        if (!digits) return "expected a non-negative integer, found '" + text + "'";
        if (ec == std::errc::result_out_of_range || end != text.data() + text.size())
          return "expected an integer from 0 to " + std::to_string(UINT64_MAX) + ", found " + text;
        return {};
      },
      "INTEGER in [0, 2^64)", "seed");
}

CLI::Validator seconds_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto value = core::parse_number(text);
        if (!value || !(*value > 0)) return "expected a number of seconds above 0, found '" + text + "'";
        return {};
      },
      "SECONDS > 0", "seconds");
}

CLI::Validator number_check(double least, double most, const std::string& what) {
  const std::string range = core::number_text(least) + " to " + core::number_text(most);
  return CLI::Validator(
      [least, most, what, range](std::string& text) -> std::string {
        const auto value = core::parse_number(text);
        if (!value || !(*value >= least) || !(*value <= most))
          return "expected " + range + " " + what + ", found '" + text + "'";
        return {};
      },
      "NUMBER in [" + range + "]", what);
}

CLI::Validator window_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto value = core::parse_number(text);
        if (!value || !(*value >= run::kMinWindow) || !(*value <= scenario::ScenarioLimits::max_time))
          return "expected a window of 0.001 to 1e8 seconds, found '" + text + "'";
        return {};
      },
      "SECONDS in [0.001, 1e8]", "window");
}

CLI::Validator metres_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto value = core::parse_number(text);
        if (!value || *value < 0) return "expected a number of metres, 0 or more, found '" + text + "'";
        return {};
      },
      "METRES >= 0", "metres");
}

}  // namespace itplan::cli
