#include <itplan/core/Numbers.hpp>
#include <itplan/io/Arrivals.hpp>

#include <itplan/io/JsonText.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace itplan::io {
namespace {

// Larger files are refused rather than read (a stream of 100,000 payloads is some 10 MiB).
constexpr std::uintmax_t kMaxArrivalsBytes = 64u << 20;
// A task object nests two levels ({"start": [x, y]}); a list of them three.
constexpr int kMaxArrivalDepth = 8;

double number(const nlohmann::json& object, const char* key) {
  const auto& v = object.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw ArrivalError(key, "expected a number, found " + json_excerpt(v));
  return v.get<double>();
}

geometry::Point2 point(const nlohmann::json& object, const char* key) {
  const auto& v = object.at(key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() || !std::isfinite(v[0].get<double>()) ||
      !std::isfinite(v[1].get<double>()))
    throw ArrivalError(key, "expected [x, y] (two numbers), found " + json_excerpt(v));
  return {v[0].get<double>(), v[1].get<double>()};
}

// The column of `"key"` in the line (1 when it is not there).
int column_of(const std::string& line, const std::string& key) {
  if (key.empty()) return 1;
  const auto at = line.find("\"" + key + "\"");
  return at == std::string::npos ? 1 : static_cast<int>(at) + 1;
}

std::string seconds(double t) {
  std::ostringstream out = core::text_stream();
  out << t << " s";
  return out.str();
}

}  // namespace

scenario::Task arrival_from_json(const nlohmann::json& object, std::optional<double> default_release) {
  if (!object.is_object()) throw ArrivalError("", "expected a task object {\"name\": ..., \"start\": [x, y], ...}");
  static const std::set<std::string> known{"name", "start", "goal", "radius", "release"};
  for (const auto& [key, value] : object.items())
    if (!known.count(key)) throw ArrivalError(key, "unknown key; expected one of name, start, goal, radius, release");
  for (const char* key : {"name", "start", "goal"})
    if (!object.contains(key)) throw ArrivalError(key, "missing; a task needs a name, a start and a goal");
  scenario::Task task;
  if (!object["name"].is_string() || object["name"].get<std::string>().empty())
    throw ArrivalError("name", "expected a non-empty string, found " + json_excerpt(object["name"]));
  task.name = object["name"].get<std::string>();
  task.start = point(object, "start");
  task.goal = point(object, "goal");
  if (object.contains("radius")) task.radius = number(object, "radius");
  if (object.contains("release")) {
    task.release = number(object, "release");
  } else if (default_release) {
    task.release = *default_release;
  } else {
    throw ArrivalError("release", "missing; each line of an arrivals file needs its release time in seconds");
  }
  if (task.release < 0 || task.release > scenario::ScenarioLimits::max_time)
    throw ArrivalError("release", "expected a release time from 0 to " + seconds(scenario::ScenarioLimits::max_time) +
                                      ", found " + seconds(task.release));
  return task;
}

std::vector<scenario::Task> read_arrivals_text(const std::string& text, const std::string& file,
                                               const scenario::Scenario& scenario) {
  std::vector<scenario::Task> tasks;
  std::vector<int> lines;  // of each task
  std::vector<std::string> texts;
  std::vector<Diagnostic> problems;
  const auto fail = [&](int line, int column, std::string path, std::string message) {
    problems.push_back({scenario::Severity::error, file, line, column, std::move(path), std::move(message)});
  };
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    nlohmann::json object;
    try {
      object = parse_json_text(line, kMaxArrivalDepth);
    } catch (const JsonTextError& e) {
      fail(number, static_cast<int>(std::min(e.offset + 1, line.size() + 1)), e.field,
           "expected one JSON object a line: " + e.message);
      continue;
    }
    try {
      scenario::Task task = arrival_from_json(object);
      if (!tasks.empty() && task.release < tasks.back().release)
        throw ArrivalError("release", "expected releases in order: " + seconds(task.release) + " comes after " +
                                          seconds(tasks.back().release));
      tasks.push_back(std::move(task));
      lines.push_back(number);
      texts.push_back(line);
    } catch (const ArrivalError& e) {
      fail(number, column_of(line, e.field), e.field, e.message);
    }
  }
  if (problems.empty()) {
    // The scenario's rules for tasks, each problem at its line.
    for (const scenario::Problem& p : scenario::check_tasks(scenario, tasks)) {
      if (p.severity != scenario::Severity::error) continue;
      const auto open = p.path.find('['), close = p.path.find(']');
      const std::size_t i = std::stoul(p.path.substr(open + 1, close - open - 1));
      const std::string field = close + 2 < p.path.size() ? p.path.substr(close + 2) : "";
      fail(lines[i], column_of(texts[i], field), field, p.message);
    }
  }
  if (tasks.empty() && problems.empty()) fail(1, 1, "", "expected at least one task (one JSON object a line)");
  if (!problems.empty()) throw InputError(std::move(problems));
  return tasks;
}

std::vector<scenario::Task> read_arrivals_file(const std::string& path, const scenario::Scenario& scenario) {
  const auto reject = [&](const std::string& why) {
    throw InputError({{scenario::Severity::error, path, 1, 1, "", "cannot read the arrivals: " + why}});
  };
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) reject("no such file");
  if (!std::filesystem::is_regular_file(path, ec)) reject("not a regular file");
  if (std::filesystem::file_size(path, ec) > kMaxArrivalsBytes) reject("the file is larger than 64 MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) reject("cannot open it");
  std::ostringstream content;
  content << in.rdbuf();
  return read_arrivals_text(content.str(), path, scenario);
}

std::string arrivals_jsonl(const std::vector<scenario::Task>& tasks) {
  std::string out;
  for (const auto& t : tasks) {
    const nlohmann::json object = {{"name", t.name},
                                   {"start", {t.start.x(), t.start.y()}},
                                   {"goal", {t.goal.x(), t.goal.y()}},
                                   {"radius", t.radius},
                                   {"release", t.release}};
    out += object.dump() + "\n";
  }
  return out;
}

}  // namespace itplan::io
