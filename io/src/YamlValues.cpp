#include "detail/YamlValues.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

namespace itplan::io::detail {
namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// YAML's spellings of infinity and not-a-number, and the C ones from_chars takes.
bool names_non_finite(const std::string& text) {
  std::string s = lower(text);
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.erase(0, 1);
  return s == ".inf" || s == ".nan" || s == "inf" || s == "nan" || s == "infinity";
}

std::string shorten(const std::string& s) { return s.size() > 40 ? s.substr(0, 37) + "..." : s; }

}  // namespace

bool is_plain_scalar(const YAML::Node& node) {
  return node.IsScalar() && node.Tag() != "!" && node.Tag() != "tag:yaml.org,2002:str";
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  if (node.IsNull()) return "null";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) {
    const std::size_t n = node.size();
    return "a sequence of " + std::to_string(n) + (n == 1 ? " item" : " items");
  }
  const std::string& s = node.Scalar();
  double d;
  if (is_plain_scalar(node) && parse_double(s, d).ok) return "the number " + s;
  return "the string '" + shorten(s) + "'";
}

Parsed parse_double(const std::string& text, double& out) {
  if (names_non_finite(text)) return {false, "expected a finite number, found '" + text + "'"};
  std::string_view s = text;
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return {false, "expected a number, found an empty value"};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if (ec == std::errc::result_out_of_range)
    return {false, "expected a finite number, found '" + shorten(text) + "', which is out of the range of a double"};
  if (ec != std::errc() || end != s.data() + s.size())
    return {false, "expected a number, found '" + shorten(text) + "'"};
  if (!std::isfinite(out)) return {false, "expected a finite number, found '" + shorten(text) + "'"};
  return {true, {}};
}

Parsed parse_int64(const std::string& text, std::int64_t& out) {
  std::string_view s = text;
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if (ec == std::errc::result_out_of_range)
    return {false, "expected an integer, found '" + shorten(text) + "', which is too large"};
  if (ec != std::errc() || end != s.data() + s.size() || s.empty())
    return {false, "expected an integer, found '" + shorten(text) + "'"};
  return {true, {}};
}

Parsed parse_uint64(const std::string& text, std::uint64_t& out) {
  std::string_view s = text;
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  const std::string expected = "expected a non-negative integer below 2^64, found '" + shorten(text) + "'";
  if (!s.empty() && s[0] == '-') return {false, expected};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return {false, expected};
  return {true, {}};
}

std::string closest(std::string_view word, const std::vector<std::string_view>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto candidate : candidates) {
    // Levenshtein distance, one row at a time.
    std::vector<std::size_t> row(candidate.size() + 1);
    for (std::size_t j = 0; j <= candidate.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= word.size(); ++i) {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= candidate.size(); ++j) {
        const std::size_t above = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (word[i - 1] == candidate[j - 1] ? 0 : 1)});
        diagonal = above;
      }
    }
    if (row.back() < best_distance) {
      best_distance = row.back();
      best = candidate;
    }
  }
  return best;
}

}  // namespace itplan::io::detail
