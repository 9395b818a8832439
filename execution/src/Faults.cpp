#include <itplan/execution/Faults.hpp>

#include <itplan/Error.hpp>
#include <itplan/core/Numbers.hpp>

#include <algorithm>
#include <string_view>

namespace itplan::execution {
namespace {

std::vector<std::string_view> split(std::string_view text, char sep) {
  std::vector<std::string_view> out;
  std::size_t from = 0;
  for (std::size_t i = 0; i <= text.size(); ++i)
    if (i == text.size() || text[i] == sep) {
      out.push_back(text.substr(from, i - from));
      from = i + 1;
    }
  return out;
}

double number(std::string_view part, const std::string& text, const char* what, const char* form) {
  const auto v = core::parse_number(part);
  if (!v || *v < 0.0)
    throw UsageError("'" + text + "': " + what + " is not a number of 0 or more (expected " + form + ")");
  return *v;
}

}  // namespace

Delays parse_delays(const std::string& text) {
  constexpr const char* form = "RATE:MIN:MAX, stops a second of driving and their shortest and longest seconds";
  const auto parts = split(text, ':');
  if (parts.size() != 3) throw UsageError("'" + text + "': expected " + form);
  Delays d{number(parts[0], text, "RATE", form), number(parts[1], text, "MIN", form),
           number(parts[2], text, "MAX", form)};
  if (d.max < d.min) throw UsageError("'" + text + "': MAX is below MIN (expected " + form + ")");
  return d;
}

Breakdown parse_breakdown(const std::string& text, const std::vector<std::string>& robots) {
  constexpr const char* form = "ROBOT@T or ROBOT@T:DURATION, seconds";
  const auto at = text.rfind('@');
  if (at == std::string::npos || at == 0) throw UsageError("'" + text + "': expected " + form);
  const std::string name = text.substr(0, at);
  const auto it = std::find(robots.begin(), robots.end(), name);
  if (it == robots.end()) throw UsageError("'" + text + "': the scenario has no robot " + name);
  const auto parts = split(std::string_view(text).substr(at + 1), ':');
  if (parts.size() > 2) throw UsageError("'" + text + "': expected " + form);
  Breakdown b{static_cast<int>(it - robots.begin()), number(parts[0], text, "T", form), std::nullopt};
  if (parts.size() == 2) b.duration = number(parts[1], text, "DURATION", form);
  return b;
}

Closure parse_closure(const std::string& text, int placements) {
  constexpr const char* form = "PLACEMENT@T1:T2, the placement's index and seconds";
  const auto at = text.find('@');
  if (at == std::string::npos) throw UsageError("'" + text + "': expected " + form);
  const auto index = core::parse_number(std::string_view(text).substr(0, at));
  if (!index || *index < 0 || *index != static_cast<double>(static_cast<long>(*index)))
    throw UsageError("'" + text + "': PLACEMENT is not a placement's index (expected " + form + ")");
  if (*index >= placements)
    throw UsageError("'" + text + "': the plan has " + std::to_string(placements) + " placements, so no placement " +
                     std::to_string(static_cast<long>(*index)));
  const auto parts = split(std::string_view(text).substr(at + 1), ':');
  if (parts.size() != 2) throw UsageError("'" + text + "': expected " + form);
  Closure c{static_cast<int>(*index), number(parts[0], text, "T1", form), number(parts[1], text, "T2", form)};
  if (c.until < c.from) throw UsageError("'" + text + "': T2 is before T1 (expected " + form + ")");
  return c;
}

}  // namespace itplan::execution
