#include <itplan/io/Diagnostic.hpp>

#include <algorithm>

namespace itplan::io {
namespace {
std::string join(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics) out += (out.empty() ? "" : "\n") + d.str();
  return out;
}
}  // namespace

std::string Diagnostic::str() const {
  std::string out = file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                    (severity == scenario::Severity::error ? "error: " : "warning: ");
  if (!path.empty()) out += path + ": ";
  return out + message;
}

void SourceMap::add(const std::string& path, int line, int column, bool replace) {
  if (replace)
    positions_[path] = {line, column};
  else
    positions_.emplace(path, std::pair{line, column});
}

std::pair<int, int> SourceMap::position(std::string path) const {
  for (;;) {
    if (const auto it = positions_.find(path); it != positions_.end()) return it->second;
    const auto cut = path.find_last_of(".[");
    if (cut == std::string::npos || cut == 0) return {1, 1};
    path.erase(cut);
  }
}

Diagnostic SourceMap::error(const std::string& path, std::string message) const {
  const auto [line, column] = position(path);
  return {scenario::Severity::error, file_, line, column, path, std::move(message)};
}

InputError::InputError(std::vector<Diagnostic> diagnostics, std::shared_ptr<const scenario::Scenario> partial)
    : itplan::InputError(join(diagnostics)), diagnostics_(std::move(diagnostics)), partial_(std::move(partial)) {}

}  // namespace itplan::io
