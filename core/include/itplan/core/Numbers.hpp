// Numbers read from and written into text (options, map files, messages)
// the same whatever the process's locale (std::stod and printf follow
// LC_NUMERIC; a host program may have set "de_DE", where "0.05" is not a number).
#pragma once

#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

namespace itplan::core {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kPi = std::numbers::pi;

// The finite number that is the whole of `text` (an optional '+' or '-',
// digits, a point, an exponent); none for anything else, "inf" and "nan" included.
std::optional<double> parse_number(std::string_view text);

// `v` with `significant` digits, as printf's "%.*g" in the C locale.
std::string number_text(double v, int significant = 6);
// The shortest text that reads back as exactly `v` (files read by programs).
std::string exact_text(double v);
// `v` with `decimals` digits after the point, as printf's "%.*f" in the C locale.
std::string fixed_text(double v, int decimals);
// A string stream that writes numbers as the C locale does (no decimal comma,
// no thousands separators), whatever the program's global C++ locale.
std::ostringstream text_stream();

}  // namespace itplan::core
