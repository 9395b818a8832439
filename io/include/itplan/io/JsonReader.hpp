// One typed reader for plan.json as every reader of it needs it (the
// exports' PlanRecord, render's drawing and viewer): each value read as the
// type it must be, and one that is not refused as io::InputError at its key
// path and its line and column in the text (io/PlanText.hpp locates them).
#pragma once

#include <itplan/geometry/Pose2.hpp>
#include <itplan/scenario/Scenario.hpp>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace itplan::io {

class JsonReader {
 public:
  using json = nlohmann::json;
  // `text` is what `file` holds; both must outlive the reader.
  JsonReader(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  [[noreturn]] void reject(const std::string& path, const std::string& message) const;

  // object[key]; refused when `object` is not an object or has no `key`.
  const json& member(const json& object, const std::string& key, const std::string& path) const;
  std::string text(const json& v, const std::string& path) const;
  // A finite number within ±limit (±10^6: the scenario's coordinates).
  double number(const json& v, const std::string& path, double limit = 1e6) const;
  // A finite number of seconds.
  double seconds(const json& v, const std::string& path) const;
  const json& list(const json& v, const std::string& path, const char* what) const;
  // [x, y, theta], each within ±10^6.
  geometry::Pose2 pose(const json& v, const std::string& path) const;
  // An integer from 0 to below `count`; `what` says what it indexes.
  int index(const json& v, const std::string& path, std::size_t count, const std::string& what) const;

 private:
  const std::string& text_;
  const std::string& file_;
};

}  // namespace itplan::io
