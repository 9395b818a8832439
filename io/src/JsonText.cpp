#include <itplan/io/JsonText.hpp>

#include "detail/Utf8.hpp"

#include <set>
#include <vector>

namespace itplan::io {
namespace {

// One pass over the text as a JSON tokenizer would see it, tolerant of
// anything malformed (the parser reports that afterwards): the nesting with
// each level's key or index, so that a byte can be named by its field, and
// the keys each object has had.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : t_(text) {}

  // The first problem before nlohmann's parser sees the text, if any.
  void check(int max_depth, std::size_t invalid_utf8_at) {
    for (std::size_t i = 0; i < t_.size(); ++i) {
      const char c = t_[i];
      if (c == '"') {
        const std::size_t end = string_end(i);
        if (invalid_utf8_at >= i && invalid_utf8_at < end)
          throw JsonTextError(invalid_utf8_at, field(),
                              "expected text in UTF-8, found the byte 0x" + hex(t_[invalid_utf8_at]) + " at byte " +
                                  std::to_string(invalid_utf8_at + 1));
        if (!levels_.empty() && levels_.back().object && followed_by_colon(end)) key(i, end);
        i = end == t_.size() ? end : end - 1;
      } else if (c == '[' || c == '{') {
        if (static_cast<int>(levels_.size()) >= max_depth)
          throw JsonTextError(
              i, field(),
              "expected values nested at most " + std::to_string(max_depth) + " levels deep, found deeper ones");
        levels_.push_back({c == '{', 0, "", {}});
      } else if ((c == ']' || c == '}') && !levels_.empty()) {
        levels_.pop_back();
      } else if (c == ',' && !levels_.empty()) {
        ++levels_.back().index;
        levels_.back().key.clear();
      } else if (i == invalid_utf8_at) {
        throw JsonTextError(i, field(), "expected JSON in UTF-8, found the byte 0x" + hex(c));
      }
    }
  }

 private:
  struct Level {
    bool object;
    long index;       // of the element (arrays)
    std::string key;  // of the member (objects), decoded
    std::set<std::string> keys;
  };

  static std::string hex(char c) {
    static const char* digits = "0123456789ABCDEF";
    const auto b = static_cast<unsigned char>(c);
    return {digits[b >> 4], digits[b & 15]};
  }

  // Just past the closing quote of the string opening at `open` (or the end).
  std::size_t string_end(std::size_t open) const {
    for (std::size_t j = open + 1; j < t_.size(); ++j) {
      if (t_[j] == '\\')
        ++j;
      else if (t_[j] == '"')
        return j + 1;
    }
    return t_.size();
  }

  bool followed_by_colon(std::size_t from) const {
    std::size_t j = from;
    while (j < t_.size() && (t_[j] == ' ' || t_[j] == '\t' || t_[j] == '\n' || t_[j] == '\r')) ++j;
    return j < t_.size() && t_[j] == ':';
  }

  void key(std::size_t open, std::size_t end) {
    std::string name;
    try {  // decoded, so that "\u006eame" is "name"; a string is shallow
      name = nlohmann::json::parse(t_.substr(open, end - open)).get<std::string>();
    } catch (const nlohmann::json::exception&) {
      return;  // malformed: the parser will say so
    }
    Level& level = levels_.back();
    level.key = name;
    if (!level.keys.insert(name).second)
      throw JsonTextError(open, field(), "expected each key once in an object, found '" + name + "' again");
  }

  // The field of the innermost value: its first key, after the index of a
  // list at the top ("[2].name", "start").
  std::string field() const {
    std::string out;
    for (std::size_t k = 0; k < levels_.size(); ++k) {
      const Level& level = levels_[k];
      if (level.object) {
        if (level.key.empty()) break;
        out += (out.empty() ? "" : ".") + level.key;
        break;
      }
      if (k > 0) break;
      out += "[" + std::to_string(level.index) + "]";
    }
    return out;
  }

  std::string_view t_;
  std::vector<Level> levels_;
};

}  // namespace

std::size_t first_too_deep(std::string_view text, int max_depth) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string_view::npos;
}

nlohmann::json parse_json_text(std::string_view text, int max_depth) {
  const auto invalid = detail::first_invalid_utf8(text);
  Scanner(text).check(max_depth, invalid.value_or(std::string_view::npos));
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
    // nlohmann's message quotes the last token read, which the checks above
    // made UTF-8; cut control bytes anyway.
    std::string why = e.what();
    for (char& c : why)
      if (static_cast<unsigned char>(c) < 0x20) c = ' ';
    throw JsonTextError(at, "", "expected JSON: " + why);
  } catch (const nlohmann::json::exception& e) {  // a number too large for a double, say
    throw JsonTextError(0, "", std::string("expected JSON: ") + e.what());
  }
}

std::string json_excerpt(const nlohmann::json& value, std::size_t max_chars) {
  std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (text.size() <= max_chars) return text;
  std::size_t cut = max_chars;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;  // not inside a character
  return text.substr(0, cut) + "...";
}

}  // namespace itplan::io
