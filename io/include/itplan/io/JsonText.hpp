// JSON from outside (an arrivals line, a request body to the planning
// service), refused before anything recurses over it or echoes it back:
// nested deeper than a limit (dumping a value 70,000 arrays deep overflows
// the stack), not UTF-8 (nlohmann's dump throws on it), or an object that
// repeats a key (nlohmann keeps the last one silently). Each refusal names
// the byte and the field it lies in ("start", or "[2].name" in a list).
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace itplan::io {

struct JsonTextError : std::runtime_error {
  JsonTextError(std::size_t at, std::string field_name, std::string what_was_expected)
      : std::runtime_error(field_name.empty() ? what_was_expected : field_name + ": " + what_was_expected),
        offset(at),
        field(std::move(field_name)),
        message(std::move(what_was_expected)) {}
  std::size_t offset;  // of the offending byte, from 0
  std::string field;   // "" for the value as a whole
  std::string message;
};

// The first bracket that opens a level deeper than `max_depth`; npos when none.
std::size_t first_too_deep(std::string_view text, int max_depth);

// Parses `text` (throws JsonTextError). Messages are valid UTF-8.
nlohmann::json parse_json_text(std::string_view text, int max_depth);

// A JSON value as text safe to echo back in a message: cut to `max_chars`
// (with "..." when cut), never invalid UTF-8.
std::string json_excerpt(const nlohmann::json& value, std::size_t max_chars = 200);

}  // namespace itplan::io
