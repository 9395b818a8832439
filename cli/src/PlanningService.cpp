#include "PlanningService.hpp"

#include <itplan/io/Arrivals.hpp>
#include <itplan/io/PlanWriter.hpp>
#include <itplan/render/Picture.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <variant>

namespace itplan::cli {
namespace {

using nlohmann::json;

ServiceResponse bad_request(const std::string& field, const std::string& message) {
  return {400, json{{"error", field.empty() ? message : field + ": " + message}, {"field", field}}.dump() + "\n"};
}

ServiceResponse ok(const json& body) { return {200, body.dump() + "\n"}; }

double event_time(const planner::PlanResult& r, int task, schedule::EventKind kind) {
  for (const auto& e : r.schedule.events)
    if (e.task == task && e.kind == kind) return e.time;
  return -1.0;
}

// The request's body as JSON, or why not (`expected` says what it should be).
std::variant<json, ServiceResponse> parse_body(const std::string& body, const std::string& expected) {
  try {
    return json::parse(body);
  } catch (const json::exception& e) {  // not JSON, or a number out of range
    return bad_request("", "expected " + expected + ": " + e.what());
  }
}

json time_or_null(double t) { return t >= 0 ? json(t) : json(nullptr); }

// A number of seconds as text, all of it ("12abc", "nan" are not).
std::optional<double> seconds_of(const std::string& text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace

PlanningService::PlanningService(planner::Planner& planner, std::uint64_t seed)
    : planner_(planner), seed_(seed), session_(planner) {}

void PlanningService::catch_up() {
  if (wall_ && wall_() > session_.clock()) session_.advance(wall_());
}

scenario::Scenario PlanningService::scenario_of_plan() const {
  scenario::Scenario s = planner_.scenario();
  s.tasks = session_.plan().queried;  // files and pictures name the session's tasks
  return s;
}

std::string PlanningService::plan_text() const { return io::plan_json(scenario_of_plan(), session_.plan(), seed_); }

ServiceResponse PlanningService::post_tasks(const std::string& body) {
  const std::lock_guard<std::mutex> guard(lock_);
  catch_up();
  auto body_json = parse_body(body, "a task object or a list of them as JSON");
  if (auto* bad = std::get_if<ServiceResponse>(&body_json)) return *bad;
  const json& parsed = std::get<json>(body_json);
  const bool list = parsed.is_array();
  if (list && parsed.empty()) return bad_request("", "expected at least one task");
  std::vector<scenario::Task> tasks;
  const json items = list ? parsed : json::array({parsed});
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string where = list ? "[" + std::to_string(i) + "]" : "";
    try {
      tasks.push_back(io::arrival_from_json(items[i], session_.clock()));
    } catch (const io::ArrivalError& e) {
      return bad_request(where.empty() ? e.field : where + (e.field.empty() ? "" : "." + e.field), e.message);
    }
  }
  const int first = static_cast<int>(session_.plan().queried.size());
  try {
    session_.add(tasks, session_.clock());
  } catch (const scenario::InvalidScenario& e) {
    // "tasks[i].goal" as the request has it: "goal", or "[i].goal" in a list.
    const scenario::Problem& p = e.problems().front();
    const auto open = p.path.find('['), close = p.path.find(']');
    std::string field = p.path;
    if (open != std::string::npos && close != std::string::npos) {
      const std::string key = close + 2 <= p.path.size() ? p.path.substr(close + 2) : "";
      field = list ? p.path.substr(open, close - open + 1) + (key.empty() ? "" : "." + key) : key;
    }
    return bad_request(field, p.message);
  }
  ++version_;
  json out = json::array();
  const planner::PlanResult& plan = session_.plan();
  for (int t = first; t < static_cast<int>(plan.queried.size()); ++t)
    out.push_back({{"task", plan.queried[t].name},
                   {"status", planner::to_string(plan.tasks[t].status)},
                   {"release", plan.queried[t].release},
                   {"pickup", time_or_null(event_time(plan, t, schedule::EventKind::pickup))},
                   {"delivered", time_or_null(event_time(plan, t, schedule::EventKind::dropoff))}});
  return ok({{"clock", session_.clock()}, {"tasks", out}});
}

ServiceResponse PlanningService::get_plan() {
  const std::lock_guard<std::mutex> guard(lock_);
  catch_up();
  return {200, plan_text()};
}

ServiceResponse PlanningService::get_robots(const std::optional<std::string>& t) {
  const std::lock_guard<std::mutex> guard(lock_);
  catch_up();
  double at = session_.clock();
  if (t) {
    const auto value = seconds_of(*t);
    if (!value || *value < 0) return bad_request("t", "expected a time in seconds, at least 0, found '" + *t + "'");
    at = *value;
  }
  json robots = json::array();
  const auto& schedule = session_.plan().schedule;
  for (std::size_t r = 0; r < schedule.robots.size(); ++r) {
    const geometry::Pose2 p = schedule.robots[r].at(at);
    robots.push_back({{"robot", planner_.scenario().robots[r].name}, {"pose", {p.x, p.y, p.theta}}});
  }
  return ok({{"t", at}, {"robots", robots}});
}

ServiceResponse PlanningService::post_advance(const std::string& body) {
  const std::lock_guard<std::mutex> guard(lock_);
  catch_up();
  auto body_json = parse_body(body, "{\"now\": SECONDS}");
  if (auto* bad = std::get_if<ServiceResponse>(&body_json)) return *bad;
  const json& parsed = std::get<json>(body_json);
  if (!parsed.is_object() || !parsed.contains("now")) return bad_request("now", "missing; expected {\"now\": SECONDS}");
  for (const auto& [key, value] : parsed.items())
    if (key != "now") return bad_request(key, "unknown key; expected only now");
  const json& now = parsed["now"];
  if (!now.is_number() || !std::isfinite(now.get<double>()))
    return bad_request("now", "expected a number of seconds, found " + now.dump());
  if (now.get<double>() < session_.clock())
    return bad_request(
        "now", "expected no earlier than the clock, " + std::to_string(session_.clock()) + " s; found " + now.dump());
  session_.advance(now.get<double>());
  ++version_;
  return ok({{"clock", session_.clock()}});
}

ServiceResponse PlanningService::get_version() {
  const std::lock_guard<std::mutex> guard(lock_);
  catch_up();
  return ok({{"version", version_}, {"clock", session_.clock()}});
}

ServiceResponse PlanningService::get_viewer() {
  const std::lock_guard<std::mutex> guard(lock_);
  catch_up();
  const scenario::Scenario s = scenario_of_plan();
  std::string html =
      render::plan_html(s, render::drawing_of(s, session_.plan()), io::plan_json(s, session_.plan(), seed_), "/plan");
  // Live: opens at the clock, follows it, and reloads when the plan changes.
  const std::string clock = std::to_string(session_.clock());
  const std::string live = "<script>\n(function () {\n  const version = " + std::to_string(version_) +
                           ";\n  let clock = " + clock + ";\n  if (!location.hash) location.hash = 't=" + clock +
                           "';\n  setInterval(async function () {\n    try {\n"
                           "      const v = await (await fetch('/version')).json();\n"
                           "      if (v.clock !== clock) { clock = v.clock; location.hash = 't=' + clock; }\n"
                           "      if (v.version !== version) location.reload();\n"
                           "    } catch (e) { /* the service stopped: stay as it was */ }\n"
                           "  }, 1000);\n})();\n</script>\n";
  const auto body = html.find("<body>\n");
  if (body != std::string::npos) html.insert(body + 7, live);
  return {200, html, "text/html; charset=utf-8"};
}

}  // namespace itplan::cli
