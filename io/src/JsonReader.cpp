#include <itplan/io/JsonReader.hpp>

#include <itplan/io/PlanText.hpp>

#include <cmath>

namespace itplan::io {

void JsonReader::reject(const std::string& path, const std::string& message) const {
  reject_at_path(text_, file_, path, message);
}

const JsonReader::json& JsonReader::member(const json& object, const std::string& key, const std::string& path) const {
  if (!object.is_object() || !object.contains(key)) reject(path, "expected '" + key + "'");
  return object[key];
}

std::string JsonReader::text(const json& v, const std::string& path) const {
  if (!v.is_string()) reject(path, "expected a string");
  return v.get<std::string>();
}

double JsonReader::number(const json& v, const std::string& path, double limit) const {
  if (!v.is_number()) reject(path, "expected a number");
  const double value = v.get<double>();
  if (!std::isfinite(value) || std::abs(value) > limit)
    reject(path, "expected a finite number within ±" + std::string(limit > 1e6 ? "10^12" : "10^6"));
  return value;
}

double JsonReader::seconds(const json& v, const std::string& path) const {
  if (!v.is_number() || !std::isfinite(v.get<double>())) reject(path, "expected a number of seconds");
  return v.get<double>();
}

const JsonReader::json& JsonReader::list(const json& v, const std::string& path, const char* what) const {
  if (!v.is_array()) reject(path, std::string("expected a list of ") + what);
  return v;
}

geometry::Pose2 JsonReader::pose(const json& v, const std::string& path) const {
  if (!v.is_array() || v.size() != 3) reject(path, "expected a pose [x, y, theta]");
  return {number(v[0], path + "[0]"), number(v[1], path + "[1]"), number(v[2], path + "[2]")};
}

int JsonReader::index(const json& v, const std::string& path, std::size_t count, const std::string& what) const {
  if (!v.is_number_integer() || v.get<long>() < 0 || v.get<long>() >= static_cast<long>(count))
    reject(path, "expected the index of " + what);
  return v.get<int>();
}

}  // namespace itplan::io
