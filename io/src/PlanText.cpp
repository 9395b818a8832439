#include <itplan/io/PlanText.hpp>

#include <itplan/io/Diagnostic.hpp>
#include <itplan/io/JsonText.hpp>

#include <cstdlib>

namespace itplan::io {
namespace {

[[noreturn]] void reject_at(const std::string& text, const std::string& file, std::size_t offset,
                            const std::string& message) {
  const auto [line, column] = line_column(text, offset);
  throw InputError({Diagnostic{scenario::Severity::error, file, line, column, "", message}});
}

// A JSON scanner just good enough to find where a key path's value starts;
// the text has been parsed already, so it is well formed and shallow.
class Locator {
 public:
  explicit Locator(const std::string& text) : t_(text) {}

  std::size_t find(const std::string& path) {
    std::size_t at = skip_space(0);
    std::size_t i = 0;
    while (i < path.size()) {
      if (path[i] == '.') ++i;
      if (path[i] == '[') {
        const std::size_t close = path.find(']', i);
        if (close == std::string::npos) return at;
        const long index = std::strtol(path.c_str() + i + 1, nullptr, 10);
        i = close + 1;
        const std::size_t next = element(at, index);
        if (next == std::string::npos) return at;
        at = next;
      } else {
        std::size_t end = path.find_first_of(".[", i);
        if (end == std::string::npos) end = path.size();
        const std::size_t next = member(at, path.substr(i, end - i));
        i = end;
        if (next == std::string::npos) return at;
        at = next;
      }
    }
    return at;
  }

 private:
  std::size_t skip_space(std::size_t i) const {
    while (i < t_.size() && (t_[i] == ' ' || t_[i] == '\n' || t_[i] == '\r' || t_[i] == '\t')) ++i;
    return i;
  }
  std::size_t skip_string(std::size_t i) const {  // at the opening quote; returns past the closing one
    for (++i; i < t_.size(); ++i) {
      if (t_[i] == '\\')
        ++i;
      else if (t_[i] == '"')
        return i + 1;
    }
    return t_.size();
  }
  std::size_t skip_value(std::size_t i) const {
    i = skip_space(i);
    if (i >= t_.size()) return i;
    if (t_[i] == '"') return skip_string(i);
    if (t_[i] == '[' || t_[i] == '{') {
      int depth = 0;
      for (; i < t_.size(); ++i) {
        if (t_[i] == '"') {
          i = skip_string(i) - 1;
        } else if (t_[i] == '[' || t_[i] == '{') {
          ++depth;
        } else if ((t_[i] == ']' || t_[i] == '}') && --depth == 0) {
          return i + 1;
        }
      }
      return i;
    }
    while (i < t_.size() && t_[i] != ',' && t_[i] != ']' && t_[i] != '}' && t_[i] != ' ' && t_[i] != '\n') ++i;
    return i;
  }
  std::size_t element(std::size_t at, long index) const {
    if (at >= t_.size() || t_[at] != '[' || index < 0) return std::string::npos;
    std::size_t i = skip_space(at + 1);
    for (long k = 0; i < t_.size() && t_[i] != ']'; ++k) {
      if (k == index) return i;
      i = skip_space(skip_value(i));
      if (i < t_.size() && t_[i] == ',') i = skip_space(i + 1);
    }
    return std::string::npos;
  }
  std::size_t member(std::size_t at, const std::string& key) const {
    if (at >= t_.size() || t_[at] != '{') return std::string::npos;
    std::size_t i = skip_space(at + 1);
    while (i < t_.size() && t_[i] == '"') {
      const std::size_t key_end = skip_string(i);
      const bool match = t_.compare(i + 1, key_end - i - 2, key) == 0 && key_end - i - 2 == key.size();
      i = skip_space(key_end);
      if (i < t_.size() && t_[i] == ':') i = skip_space(i + 1);
      if (match) return i;
      i = skip_space(skip_value(i));
      if (i < t_.size() && t_[i] == ',') i = skip_space(i + 1);
    }
    return std::string::npos;
  }

  const std::string& t_;
};

}  // namespace

std::pair<int, int> locate_key_path(const std::string& text, const std::string& path) {
  return line_column(text, Locator(text).find(path));
}

void reject_at_path(const std::string& text, const std::string& file, const std::string& path,
                    const std::string& message) {
  const auto [line, column] = locate_key_path(text, path);
  throw InputError({Diagnostic{scenario::Severity::error, file, line, column, path, message}});
}

std::pair<int, int> line_column(const std::string& text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

nlohmann::json parse_plan_text(const std::string& text, const std::string& file) {
  if (const std::size_t at = first_too_deep(text, kMaxPlanDepth); at != std::string::npos)
    reject_at(text, file, at,
              "expected plan.json, found values nested more than " + std::to_string(kMaxPlanDepth) + " levels deep");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    reject_at(text, file, e.byte > 0 ? e.byte - 1 : 0, std::string("expected plan.json (JSON): ") + e.what());
  } catch (const nlohmann::json::exception& e) {  // a number too large for a double, say (found by fuzzing)
    reject_at(text, file, 0, std::string("expected plan.json (JSON): ") + e.what());
  }
}

}  // namespace itplan::io
