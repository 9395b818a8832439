// Checks of command-line values that CLI11's own validators let through:
// seeds must be what the scenario file accepts, times must be real numbers.
#pragma once

#include <CLI/CLI.hpp>

namespace itplan::cli {

// A non-negative integer that fits 64 bits, written in decimal digits ("-5"
// and "99999999999999999999" are refused instead of wrapped or saturated).
CLI::Validator seed_check();

// A finite number of seconds above 0 ("nan" and "inf" are refused).
CLI::Validator seconds_check();

// A number from `least` to `most` ("nan" refused, which CLI::Range lets through).
CLI::Validator number_check(double least, double most, const std::string& what);

// simulate's --window: run::kMinWindow to the longest time a scenario holds.
CLI::Validator window_check();

// A finite number of metres, 0 or more ("nan" and "-1" are refused, without
// CLI11's range message that prints the largest double in full).
CLI::Validator metres_check();

}  // namespace itplan::cli
