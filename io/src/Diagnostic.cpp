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
                    (severity == search::Severity::error ? "error: " : "warning: ");
  if (!path.empty()) out += path + ": ";
  return out + message;
}

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace itplan::io
