#include <itplan/core/Numbers.hpp>

#include <charconv>
#include <cmath>
#include <locale>

namespace itplan::core {

std::optional<double> parse_number(std::string_view text) {
  // from_chars takes no '+' (strtod does); a sign after it stays refused.
  if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string number_text(double v, int significant) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, significant);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

std::string exact_text(double v) {
  char buffer[32];  // the longest shortest form of a double has 24 characters
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

std::string fixed_text(double v, int decimals) {
  char buffer[400];  // DBL_MAX in fixed notation has 309 digits
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, decimals);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

std::ostringstream text_stream() {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  return s;
}

}  // namespace itplan::core
