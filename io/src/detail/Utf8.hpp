// Where text stops being UTF-8: YAML 1.2 files are Unicode, and every name
// read from one ends up in plan.json, which must be valid UTF-8.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace itplan::io::detail {

// The offset of the first byte that does not begin or continue a well-formed
// UTF-8 sequence (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF).
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

}  // namespace itplan::io::detail
