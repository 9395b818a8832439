// Reading typed values from yaml-cpp nodes with our own rules: numbers must be
// plain (unquoted) and finite, integers must be integers, and every failure
// says what was expected and what was found.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace itplan::io::detail {

// "a mapping", "a sequence of 2 items", "the string 'abc'", "null", ...
std::string describe(const YAML::Node& node);

// Quoted scalars and those tagged !!str are strings, never numbers.
bool is_plain_scalar(const YAML::Node& node);

struct Parsed {
  bool ok = false;
  std::string why;  // when not ok, the message: "expected a finite number, found '.nan'"
};

Parsed parse_double(const std::string& text, double& out);
Parsed parse_int64(const std::string& text, std::int64_t& out);
Parsed parse_uint64(const std::string& text, std::uint64_t& out);

// The candidate closest to `word` by edit distance, or empty when none is close.
std::string closest(std::string_view word, const std::vector<std::string_view>& candidates);

}  // namespace itplan::io::detail
