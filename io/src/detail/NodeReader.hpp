// The scenario loader's typed node reader (io/src/ScenarioLoader.cpp): every
// problem collected with its place, not only the first; values read as the
// types formats.md section 1 names (numbers, integers, booleans, one of
// some words, points, poses, polygons); where each key is recorded for the
// messages of the checks that run later; and pass 1, the document's shape
// (nesting, size, duplicate keys). ScenarioSections.hpp reads the sections with it.
#pragma once

#include <itplan/core/Numbers.hpp>
#include <itplan/io/Diagnostic.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include "YamlValues.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace itplan::io::detail {

using geometry::Point2;
using geometry::Pose2;
using scenario::Severity;
using Keys = std::vector<std::string_view>;

inline std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}
inline std::string index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

class NodeReader {
 public:
  NodeReader(std::string file, std::size_t text_size, bool strict, bool world_only = false)
      : file_(file), strict_(strict), world_only_(world_only), node_budget_(text_size + 64), source_(std::move(file)) {}

  const SourceMap& source() const { return source_; }
  bool world_alone() const { return world_alone_; }

  std::vector<Diagnostic>& diagnostics() { return out_; }
  bool has_errors() const {
    return std::any_of(out_.begin(), out_.end(), [](const Diagnostic& d) { return d.severity == Severity::error; });
  }

  void report(Severity severity, const YAML::Mark& mark, std::string path, std::string message) {
    if (strict_) severity = Severity::error;
    out_.push_back({severity, file_, std::max(1, mark.line + 1), std::max(1, mark.column + 1), std::move(path),
                    std::move(message)});
  }
  void error(const YAML::Node& node, std::string path, std::string message) {
    failed_.push_back(path);
    report(Severity::error, node.Mark(), std::move(path), std::move(message));
  }

  // After values failed to load, pass 3 still runs, but what it finds about a
  // value that failed (and holds a default) would be noise: it is dropped.
  bool world_unusable() const {
    return std::any_of(failed_.begin(), failed_.end(), [](const std::string& f) {
      return f == "world" || f.starts_with("world.bounds") || f.starts_with("world.default_terrain");
    });
  }
  bool trustworthy(const scenario::Problem& problem) const {
    const bool geometry_failed = std::any_of(failed_.begin(), failed_.end(), [](const std::string& f) {
      return f.starts_with("world") || f.starts_with("agent_types");
    });
    if (geometry_failed && problem.path.starts_with("robots[") && problem.path.ends_with(".start")) return false;
    const std::string p = field_of(problem.path);
    return std::none_of(failed_.begin(), failed_.end(), [&](const std::string& failed) {
      const std::string f = field_of(failed);
      return within(p, f) || within(f, p);
    });
  }

  // The key a path names, without list indices below it: a polygon's point
  // "world.obstacles[0].polygon[2][1]" -> "world.obstacles[0].polygon".
  static std::string field_of(std::string path) {
    while (!path.empty() && path.back() == ']') path.erase(path.rfind('['));
    return path;
  }
  static bool within(const std::string& path, const std::string& ancestor) {
    if (ancestor.empty()) return true;
    return path.starts_with(ancestor) &&
           (path.size() == ancestor.size() || path[ancestor.size()] == '.' || path[ancestor.size()] == '[');
  }

  // Pass 1: nesting depth, total size (aliases can expand a short file without
  // bound) and duplicate keys, which yaml-cpp accepts silently.
  bool check_shape(const YAML::Node& node, const std::string& path, int depth) {
    if (--node_budget_ < 0) {
      error(node, path, "the document expands to more nodes than its size allows (aliases?)");
      return false;
    }
    if (depth > kMaxNesting) {
      error(node, path.substr(0, 60) + (path.size() > 60 ? "..." : ""),
            "nesting deeper than " + std::to_string(kMaxNesting) + " levels");
      return false;
    }
    if (node.IsSequence()) {
      std::size_t i = 0;
      for (const auto& item : node)
        if (!check_shape(item, index(path, i++), depth + 1)) return false;
    } else if (node.IsMap()) {
      std::map<std::string, YAML::Mark> seen;
      for (const auto& kv : node) {
        if (!kv.first.IsScalar()) {
          error(kv.first, path, "expected a key that is a plain name, found " + describe(kv.first));
          continue;
        }
        const std::string& key = kv.first.Scalar();
        const auto [first, fresh] = seen.emplace(key, kv.first.Mark());
        if (!fresh) {
          error(kv.first, join(path, key),
                "duplicate key '" + key + "' (first given at line " + std::to_string(first->second.line + 1) +
                    ", column " + std::to_string(first->second.column + 1) + ")");
        }
        if (!check_shape(kv.second, join(path, key), depth + 1)) return false;
      }
    }
    return true;
  }

  virtual ~NodeReader() = default;

 protected:
  // A mapping with the given keys: records where each is, warns of unknown
  // ones (naming the closest known key). False when not a mapping.
  bool expect_map(const YAML::Node& node, const std::string& path, const Keys& keys) {
    remember(path, node);
    if (!node.IsMap()) {
      error(node, path, "expected a mapping, found " + describe(node));
      return false;
    }
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) continue;
      const std::string& key = kv.first.Scalar();
      remember(join(path, key), kv.second);
      if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
      const std::string near = detail::closest(key, keys);
      report(Severity::warning, kv.first.Mark(), join(path, key),
             "unknown key '" + key + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?"));
    }
    return true;
  }

  YAML::Node field(const YAML::Node& map, const std::string& path, const char* key, bool required,
                   const char* expected) {
    YAML::Node value = map[key];
    if (!value.IsDefined() && required) error(map, path, std::string("missing key '") + key + "' (" + expected + ")");
    return value;
  }

  // Missing keys give invalid nodes, whose Mark() throws.
  void remember(const std::string& path, const YAML::Node& node) {
    if (node.IsDefined()) source_.add(path, node.Mark().line + 1, node.Mark().column + 1);
  }

  std::optional<double> number(const YAML::Node& node, const std::string& path) {
    remember(path, node);
    if (!detail::is_plain_scalar(node)) {
      error(node, path, "expected a number, found " + describe(node));
      return std::nullopt;
    }
    double value;
    if (const auto parsed = detail::parse_double(node.Scalar(), value); !parsed.ok) {
      error(node, path, parsed.why);
      return std::nullopt;
    }
    return value;
  }

  std::optional<long> integer(const YAML::Node& node, const std::string& path) {
    remember(path, node);
    std::int64_t value;
    if (!detail::is_plain_scalar(node)) {
      error(node, path, "expected an integer, found " + describe(node));
      return std::nullopt;
    }
    if (const auto parsed = detail::parse_int64(node.Scalar(), value); !parsed.ok) {
      error(node, path, parsed.why);
      return std::nullopt;
    }
    return static_cast<long>(value);
  }

  std::optional<bool> boolean(const YAML::Node& node, const std::string& path) {
    const auto word = text(node, path);
    if (word == "true") return true;
    if (word == "false") return false;
    if (word) error(node, path, "expected true or false, found '" + *word + "'");
    return std::nullopt;
  }

  // One of two words, each naming a value.
  template <class T>
  std::optional<T> either(const YAML::Node& node, const std::string& path, std::pair<const char*, T> a,
                          std::pair<const char*, T> b) {
    const auto word = text(node, path);
    if (word == a.first) return a.second;
    if (word == b.first) return b.second;
    if (word) error(node, path, std::string("expected '") + a.first + "' or '" + b.first + "', found '" + *word + "'");
    return std::nullopt;
  }

  std::optional<std::string> text(const YAML::Node& node, const std::string& path) {
    remember(path, node);
    if (!node.IsScalar() || node.IsNull()) {
      error(node, path, "expected a name, found " + describe(node));
      return std::nullopt;
    }
    return node.Scalar();
  }

  // A fixed-length list of numbers: `what` names it in messages.
  std::optional<std::vector<double>> numbers(const YAML::Node& node, const std::string& path, std::size_t count,
                                             const char* what) {
    remember(path, node);
    if (!node.IsSequence() || node.size() != count) {
      error(node, path,
            std::string("expected ") + what + " (" + std::to_string(count) + " numbers), found " + describe(node));
      return std::nullopt;
    }
    std::vector<double> out;
    bool ok = true;
    for (std::size_t i = 0; i < count; ++i) {
      const auto v = number(node[i], index(path, i));
      ok = ok && v.has_value();
      out.push_back(v.value_or(0.0));
    }
    return ok ? std::optional(out) : std::nullopt;
  }

  std::optional<Pose2> pose(const YAML::Node& node, const std::string& path) {
    const auto v = numbers(node, path, 3, "a pose [x, y, theta]");
    // A heading past a full turn is almost always degrees typed for radians.
    if (v && std::abs((*v)[2]) > 2 * std::numbers::pi) {
      const std::string heading = core::number_text((*v)[2]);
      report(Severity::warning, node[2].Mark(), path,
             "heading " + heading + " is more than a full turn: headings are in radians (" + heading +
                 " degrees would be " + core::number_text((*v)[2] * std::numbers::pi / 180) + ")");
    }
    return v ? std::optional(Pose2{(*v)[0], (*v)[1], (*v)[2]}) : std::nullopt;
  }

  std::optional<Point2> point(const YAML::Node& node, const std::string& path) {
    const auto v = numbers(node, path, 2, "a point [x, y]");
    return v ? std::optional(Point2((*v)[0], (*v)[1])) : std::nullopt;
  }

  std::optional<geometry::Polygon> polygon(const YAML::Node& node, const std::string& path) {
    remember(path, node);
    if (!node.IsSequence()) {
      error(node, path, "expected a polygon (a list of [x, y] points), found " + describe(node));
      return std::nullopt;
    }
    geometry::Polygon out;
    bool ok = true;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const auto p = point(node[i], index(path, i));
      ok = ok && p.has_value();
      if (p) out.push_back(*p);
    }
    return ok ? std::optional(out) : std::nullopt;
  }

  template <class F>
  void each_item(const YAML::Node& node, const std::string& path, const char* what, F&& f) {
    remember(path, node);
    if (!node.IsDefined() || node.IsNull()) return;
    if (!node.IsSequence()) {
      error(node, path, std::string("expected a list of ") + what + ", found " + describe(node));
      return;
    }
    for (std::size_t i = 0; i < node.size(); ++i) f(node[i], index(path, i));
  }

  template <class F>
  void each_entry(const YAML::Node& node, const std::string& path, const char* what, F&& f) {
    remember(path, node);
    if (!node.IsDefined() || node.IsNull()) return;
    if (!node.IsMap()) {
      error(node, path, std::string("expected a mapping of ") + what + " by name, found " + describe(node));
      return;
    }
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) continue;
      const std::string entry_path = join(path, kv.first.Scalar());
      source_.add(entry_path, kv.first.Mark().line + 1, kv.first.Mark().column + 1, true);  // at the name
      f(kv.first.Scalar(), kv.second, entry_path);
    }
  }

  std::string file_;
  bool strict_;
  bool world_only_;
  bool world_alone_ = false;  // read as a world without a fleet (LoadOptions::world_only)
  std::vector<std::string> failed_;
  long node_budget_;
  std::vector<Diagnostic> out_;
  SourceMap source_;
};

}  // namespace itplan::io::detail
