// The version-1 scenario reader's pipeline: the text's size and encoding,
// the YAML parse, then three passes: the document's shape (nesting, size,
// duplicate keys; detail/NodeReader.hpp), typed values into the model (every
// problem collected, not only the first; detail/ScenarioSections.hpp), then
// scenario::check_scenario for the rules that do not depend on the file,
// whose key paths are mapped back to file positions.
#include <itplan/io/ScenarioLoader.hpp>

#include <itplan/core/Numbers.hpp>

#include "detail/ScenarioSections.hpp"
#include "detail/Utf8.hpp"
#include "detail/YamlPrescan.hpp"
#include "detail/YamlValues.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

namespace itplan::io {
namespace {

using detail::ScenarioReader;
using scenario::Severity;
int line_of(std::string_view text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

[[noreturn]] void reject(const std::string& file, int line, const std::string& message) {
  throw InputError({Diagnostic{Severity::error, file, line, 1, "", message}});
}

void sort_by_position(std::vector<Diagnostic>& d) {
  std::stable_sort(d.begin(), d.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.line, a.column) < std::tie(b.line, b.column);
  });
}

}  // namespace

LoadedScenario load_scenario_text(std::string_view raw, const std::string& file_name, const LoadOptions& options) {
  if (raw.size() > kMaxScenarioBytes)
    reject(file_name, 1, "the file is larger than " + std::to_string(kMaxScenarioBytes >> 20) + " MiB");
  // Before the byte-order mark goes, so that columns count from the line's first byte.
  if (const auto bad = detail::first_invalid_utf8(raw)) {
    const std::size_t line_start = raw.rfind('\n', *bad == 0 ? 0 : *bad - 1);
    const std::size_t column = line_start == std::string_view::npos || *bad == 0 ? *bad + 1 : *bad - line_start;
    char found[8];
    std::snprintf(found, sizeof found, "0x%02X", static_cast<unsigned char>(raw[*bad]));
    throw InputError(
        {Diagnostic{Severity::error, file_name, line_of(raw, *bad), static_cast<int>(column), "",
                    std::string("expected UTF-8 text, found the byte ") + found + " (save the file as UTF-8)"}});
  }
  if (raw.substr(0, 3) == "\xEF\xBB\xBF") raw.remove_prefix(3);  // UTF-8 byte-order mark
  if (const auto nul = raw.find('\0'); nul != std::string_view::npos)
    reject(file_name, line_of(raw, nul), "the file contains a NUL byte; expected YAML text");
  std::string text;
  text.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i)
    if (!(raw[i] == '\r' && i + 1 < raw.size() && raw[i + 1] == '\n')) text.push_back(raw[i]);

  ScenarioReader reader(file_name, text.size(), options.strict, options.world_only);
  std::vector<YAML::Node> documents;
  try {
    const detail::PrescanResult scan = detail::prescan_yaml(text);
    if (scan.runaway) {
      reader.report(Severity::error, scan.runaway_mark, "",
                    "invalid YAML: the parser produced more nodes than the text holds (malformed input)");
      throw InputError(reader.diagnostics());
    }
    if (scan.documents > 1) reject(file_name, 1, "expected one YAML document, found " + std::to_string(scan.documents));
    documents = YAML::LoadAll(text);
  } catch (const YAML::DeepRecursion& e) {
    reader.report(Severity::error, e.mark, "",
                  "nesting deeper than " + std::to_string(kMaxNesting) + " levels (the parser stopped at " +
                      std::to_string(e.depth()) + ")");
    throw InputError(reader.diagnostics());
  } catch (const YAML::Exception& e) {
    reader.report(Severity::error, e.mark, "", "invalid YAML: " + e.msg);
    throw InputError(reader.diagnostics());
  }
  if (documents.empty() || documents[0].IsNull())
    reject(file_name, 1, "the file is empty; expected a mapping that starts with 'version: 1'");

  const YAML::Node& root = documents[0];
  if (!reader.check_shape(root, "", 0)) {
    sort_by_position(reader.diagnostics());
    throw InputError(reader.diagnostics());
  }
  LoadedScenario loaded;
  loaded.scenario = reader.read(root);
  if (!reader.world_unusable()) {
    scenario::ScenarioCheck check = scenario::check_scenario(loaded.scenario);
    for (auto& p : check.problems) {
      if (!reader.trustworthy(p)) continue;
      // A world alone has no fleet and no tasks by design.
      if (reader.world_alone() && (p.path == "agent_types" || p.path == "robots" || p.path == "tasks")) continue;
      const auto [line, column] = reader.source().position(p.path);
      YAML::Mark mark;
      mark.line = line - 1;
      mark.column = column - 1;
      reader.report(p.severity, mark, std::move(p.path), std::move(p.message));
    }
    loaded.free_spaces = std::move(check.free_spaces);
  }
  sort_by_position(reader.diagnostics());
  if (reader.has_errors())
    throw InputError(reader.diagnostics(), std::make_shared<const scenario::Scenario>(loaded.scenario));
  loaded.warnings = std::move(reader.diagnostics());
  loaded.source = reader.source();
  return loaded;
}

LoadedScenario load_scenario_file(const std::filesystem::path& file, const LoadOptions& options) {
  const std::string name = file.string();
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) reject(name, 1, kNoSuchFile);
  if (std::filesystem::is_directory(status)) reject(name, 1, "cannot read the file: it is a directory");
  if (!std::filesystem::is_regular_file(status)) reject(name, 1, "cannot read the file: not a regular file");
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) reject(name, 1, "cannot read the file: " + ec.message());
  if (size > kMaxScenarioBytes)
    reject(name, 1, "the file is larger than " + std::to_string(kMaxScenarioBytes >> 20) + " MiB");
  std::ifstream in(file, std::ios::binary);
  if (!in) reject(name, 1, std::string("cannot read the file: ") + std::strerror(errno));
  std::ostringstream content;
  content << in.rdbuf();
  return load_scenario_text(content.str(), name, options);
}

}  // namespace itplan::io
