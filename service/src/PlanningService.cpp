#include <itplan/schedule/PlanFacts.hpp>
#include <itplan/service/PlanningService.hpp>

#include <itplan/Error.hpp>
#include <itplan/core/Numbers.hpp>
#include <itplan/io/Arrivals.hpp>
#include <itplan/io/JsonText.hpp>
#include <itplan/io/PlanWriter.hpp>
#include <itplan/render/Picture.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <variant>

namespace itplan::service {

using nlohmann::json;

// What the plan says as of a version; shared by the versions after it that
// changed nothing (robots reporting on time, many a second).
struct PlanningService::Published {
  long version = 0;             // the version the plan last changed at
  scenario::Scenario scenario;  // with the session's tasks
  planner::PlanResult plan;
  std::string plan_text;
  std::string tasks_text;  // every task's answer (tasks_answer(0)), as a state change's answer has it
  std::vector<std::string> robot_names;
};

struct PlanningService::Snapshot {
  long version = 0;
  double clock = 0.0;
  std::shared_ptr<const Published> published;
};

namespace {

std::string json_text(const json& value) { return value.dump(-1, ' ', false, json::error_handler_t::replace); }

Response ok(const json& body) { return {200, json_text(body) + "\n"}; }

json time_or_null(double t) { return t >= 0 ? json(t) : json(nullptr); }

json promise_json(const Promise& p) {
  return {{"status", p.status}, {"pickup", time_or_null(p.pickup)}, {"delivered", time_or_null(p.delivered)}};
}

// A task whose promise moved: as now, and `was` (null: none, a task added since).
json moved_json(const std::string& task, const Promise& now, const std::optional<Promise>& was) {
  json entry = promise_json(now);
  entry["task"] = task;
  entry["was"] = was ? promise_json(*was) : json(nullptr);
  return entry;
}

std::string seconds_text(double t) { return core::number_text(t); }

// A number of seconds as text, all of it ("12abc", "nan" are not).
std::optional<double> seconds_of(const std::string& text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

// A field of the request from a scenario key path: "tasks[i].goal" is
// "goal", or "[i].goal" in a list.
std::string request_field(const std::string& path, bool list) {
  const auto open = path.find('['), close = path.find(']');
  if (open == std::string::npos || close == std::string::npos) return path;
  const std::string key = close + 2 <= path.size() ? path.substr(close + 2) : "";
  return list ? path.substr(open, close - open + 1) + (key.empty() ? "" : "." + key) : key;
}

Response busy(double waited) {
  Response r = error_response(
      429, "", "busy: another state change is under way (waited " + seconds_text(waited) + " s); try again");
  r.headers.push_back({"Retry-After", "1"});
  return r;
}

const char* const kRoutes =
    "GET /plan, GET /robots?t=T, GET /version, GET /changes?since=V, GET /, POST /tasks, POST /advance, POST "
    "/robots/NAME/state, "
    "POST /robots/NAME/down, POST /robots/NAME/up, POST /placements/I/close";

// "/robots/NAME/WHAT" or "/placements/I/close" as (what, target); none for another path.
std::optional<std::pair<std::string, std::string>> fault_route(const std::string& path) {
  for (const std::string prefix : {"/robots/", "/placements/"}) {
    if (path.rfind(prefix, 0) != 0) continue;
    const std::string rest = path.substr(prefix.size());
    const auto slash = rest.rfind('/');
    if (slash == std::string::npos || slash == 0) return std::nullopt;
    std::string what = rest.substr(slash + 1), target = rest.substr(0, slash);
    const bool robot = prefix == "/robots/";
    if (robot ? (what == "state" || what == "down" || what == "up") : what == "close")
      return std::make_pair(std::move(what), std::move(target));
  }
  return std::nullopt;
}

// A time field: a finite number, or null when `nullable`; the error when not.
std::optional<std::string> time_problem(const json& value, bool nullable) {
  if (nullable && value.is_null()) return std::nullopt;
  if (value.is_number() && std::isfinite(value.get<double>())) return std::nullopt;
  return "expected a number of seconds" + std::string(nullable ? " or null" : "") + ", found " +
         io::json_excerpt(value);
}

}  // namespace

PlanningService::PlanningService(planner::Planner& planner, std::uint64_t seed, ServiceLimits limits,
                                 core::CancelToken cancel)
    : planner_(planner), seed_(seed), limits_(limits), cancel_(std::move(cancel)), session_(planner) {
  session_.set_late_tolerance(limits_.late_tolerance);
  publish();
}

PlanningService::~PlanningService() = default;

std::chrono::milliseconds PlanningService::busy_wait() const {
  // An hour at most: a longer wait would overflow the clock's arithmetic.
  const double seconds = limits_.busy_wait >= 0 ? std::min(limits_.busy_wait, 3600.0) : 0.0;  // NaN: none
  return std::chrono::milliseconds(static_cast<long>(seconds * 1e3));
}

std::string PlanningService::start_note() const {
  const std::size_t n = planner_.scenario().tasks.size();
  if (n == 0) return {};
  return "the scenario's " + std::to_string(n) + (n == 1 ? " task is" : " tasks are") +
         " not served: the service plans only what is posted to /tasks";
}

std::shared_ptr<const PlanningService::Snapshot> PlanningService::snapshot() const {
  const std::lock_guard<std::mutex> guard(snapshot_lock_);
  return snapshot_;
}

void PlanningService::publish() {
  auto s = std::make_shared<Snapshot>();
  s->version = version_;
  s->clock = session_.clock();
  const auto before = snapshot();
  const bool same = before && published_revision_ == session_.revision();
  std::vector<Promise> promises;
  std::vector<int> robots;
  if (same) {
    s->published = before->published;
  } else {
    auto p = std::make_shared<Published>();
    p->version = version_;
    p->scenario = planner_.scenario();
    p->scenario.tasks = session_.plan().queried;  // files and pictures name the session's tasks
    p->plan = session_.plan();
    p->plan_text = io::plan_json(p->scenario, p->plan, seed_);
    p->tasks_text = json_text(tasks_answer(0));
    for (const auto& robot : planner_.scenario().robots) p->robot_names.push_back(robot.name);
    published_revision_ = session_.revision();
    promises = promises_of(p->plan);
    if (before) robots = robots_changed(before->published->plan, p->plan);
    s->published = std::move(p);
  }
  // What this version moved, against the one published before; recorded
  // with the snapshot at once, so that a reader sees both of one version.
  const std::lock_guard<std::mutex> changes(changes_lock_);
  if (same)
    changes_.record_same(version_);
  else
    changes_.record(version_, std::move(promises), std::move(robots));
  const std::lock_guard<std::mutex> guard(snapshot_lock_);
  snapshot_ = std::move(s);
}

void PlanningService::catch_up() {
  if (!wall_) return;
  const double now = std::min(wall_(), scenario::ScenarioLimits::max_time);
  if (now > session_.clock()) session_.advance(now);
}

double PlanningService::clock_now(const Snapshot& s) const {
  return wall_ ? std::max(s.clock, std::min(wall_(), scenario::ScenarioLimits::max_time)) : s.clock;
}

Response PlanningService::handle(const Request& request) {
  if (auto refused = refusal(policy_, request)) return *refused;
  const std::string& path = request.path;
  const bool get = request.method == "GET" || request.method == "HEAD";
  const bool post = request.method == "POST";
  const auto fault = fault_route(path);
  if (path == "/tasks" || path == "/advance" || fault) {
    if (post) {
      if (fault) return post_fault(fault->first, fault->second, request.body);
      return path == "/tasks" ? post_tasks(request.body) : post_advance(request.body);
    }
  } else if (path == "/plan" || path == "/robots" || path == "/version" || path == "/changes" || path == "/") {
    if (get) {
      if (path == "/plan") return get_plan();
      if (path == "/version") return get_version();
      if (path == "/changes") {
        const auto since = request.params.find("since");
        return get_changes(since == request.params.end() ? std::nullopt : std::optional(since->second));
      }
      if (path == "/") return get_viewer();
      const auto t = request.params.find("t");
      return get_robots(t == request.params.end() ? std::nullopt : std::optional(t->second));
    }
  } else {
    return error_response(404, "", "no such route: " + path + "; the routes are " + kRoutes);
  }
  Response r = error_response(405, "", request.method + " is not taken at " + path + "; the routes are " + kRoutes);
  r.headers.push_back({"Allow", path == "/tasks" || path == "/advance" || fault ? "POST" : "GET, HEAD"});
  return r;
}

std::variant<json, Response> PlanningService::parsed_body(const std::string& body) const {
  try {
    return io::parse_json_text(body, limits_.max_depth);
  } catch (const io::JsonTextError& e) {
    return error_response(400, e.field, e.message);
  }
}

std::optional<Response> PlanningService::hold_session(std::unique_lock<std::timed_mutex>& guard) {
  const auto waited_from = std::chrono::steady_clock::now();
  if (!guard.try_lock_for(busy_wait()))
    return busy(std::chrono::duration<double>(std::chrono::steady_clock::now() - waited_from).count());
  if (cancel_.cancelled()) return error_response(503, "", "the service is stopping");
  catch_up();
  return std::nullopt;
}

Response PlanningService::post_tasks(const std::string& body) {
  auto body_json = parsed_body(body);
  if (auto* refused = std::get_if<Response>(&body_json)) return *refused;
  const json& parsed = std::get<json>(body_json);
  const bool list = parsed.is_array();
  if (list && parsed.empty()) return error_response(400, "", "expected at least one task");
  const std::size_t count = list ? parsed.size() : 1;
  if (count > static_cast<std::size_t>(limits_.max_tasks))
    return error_response(413, "",
                          "expected at most " + std::to_string(limits_.max_tasks) + " tasks a request, found " +
                              std::to_string(count) + "; post them in several requests");

  std::unique_lock<std::timed_mutex> guard(session_lock_, std::defer_lock);
  if (auto refused = hold_session(guard)) return *refused;
  const double clock = session_.clock();
  std::vector<scenario::Task> tasks;
  const json items = list ? parsed : json::array({parsed});
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string where = list ? "[" + std::to_string(i) + "]" : "";
    const auto field = [&](const std::string& key) {
      return where.empty() ? key : where + (key.empty() ? "" : "." + key);
    };
    try {
      tasks.push_back(io::arrival_from_json(items[i], clock));
    } catch (const io::ArrivalError& e) {
      return error_response(400, field(e.field), e.message);
    }
    // A release before the clock would count waiting that never was.
    if (tasks.back().release < clock)
      return error_response(400, field("release"),
                            "expected no earlier than the clock, " + seconds_text(clock) + " s; found " +
                                seconds_text(tasks.back().release) + " (leave it out for the clock)");
  }
  const int first = static_cast<int>(session_.plan().queried.size());
  core::StopCondition stop = core::StopCondition::after(limits_.request_time_limit);
  stop.cancelled_by(cancel_);
  try {
    session_.add(tasks, clock, stop);
  } catch (const scenario::InvalidScenario& e) {
    const scenario::Problem& p = e.problems().front();
    return error_response(400, request_field(p.path, list), p.message);
  }
  ++version_;
  publish();
  return ok({{"clock", session_.clock()}, {"tasks", tasks_answer(first)}, {"moved", moved_answer(first)}});
}

json PlanningService::tasks_answer(int first) const {
  json out = json::array();
  const planner::PlanResult& plan = session_.plan();
  for (int t = first; t < static_cast<int>(plan.queried.size()); ++t) {
    const planner::TaskPlan& task = plan.tasks[t];
    json entry = {{"task", plan.queried[t].name},
                  {"status", planner::to_string(task.status)},
                  {"release", plan.queried[t].release},
                  {"pickup", time_or_null(schedule::event_time(plan.schedule, t, schedule::EventKind::pickup))},
                  {"delivered", time_or_null(schedule::event_time(plan.schedule, t, schedule::EventKind::dropoff))}};
    if (task.status != planner::Status::solved) {
      std::string why = task.message;
      if (task.status == planner::Status::timeout)
        why += (why.empty() ? "" : "; ") + std::string("planning took longer than the service's limit of ") +
               seconds_text(limits_.request_time_limit) +
               " s a request (serve --request-time-limit); post fewer tasks at a time";
      entry["message"] = why;
    }
    if (task.stranded)
      entry["stranded"] = {
          {"robot", planner_.scenario().robots.at(static_cast<std::size_t>(task.stranded->robot)).name},
          {"since", task.stranded->since}};
    out.push_back(std::move(entry));
  }
  return out;
}

Response PlanningService::post_fault(const std::string& what, const std::string& target, const std::string& body) {
  auto body_json = parsed_body(body);
  if (auto* refused = std::get_if<Response>(&body_json)) return *refused;
  const json& parsed = std::get<json>(body_json);
  const bool close = what == "close";
  const std::vector<std::string> keys = close             ? std::vector<std::string>{"from", "until"}
                                        : what == "state" ? std::vector<std::string>{"t", "pose"}
                                        : what == "down"  ? std::vector<std::string>{"t", "until"}
                                                          : std::vector<std::string>{"t"};
  std::string expected;
  for (const auto& k : keys) expected += (expected.empty() ? "" : ", ") + k;
  if (!parsed.is_object()) return error_response(400, "", "expected an object with " + expected);
  for (const auto& [key, value] : parsed.items())
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      return error_response(400, key, "unknown key; expected " + expected);
  for (const char* key : {"t", "from", "until"})
    if (parsed.contains(key))
      if (auto problem = time_problem(parsed[key], std::string(key) == "until" && !close))
        return error_response(400, key, *problem);
  if (close && (!parsed.contains("from") || !parsed.contains("until")))
    return error_response(400, parsed.contains("from") ? "until" : "from",
                          "missing; expected {\"from\": T1, \"until\": T2}");
  geometry::Pose2 pose;
  if (what == "state") {
    const json* p = parsed.contains("pose") ? &parsed["pose"] : nullptr;
    const bool good = p && p->is_array() && p->size() == 3 && std::all_of(p->begin(), p->end(), [](const json& v) {
                        return v.is_number() && std::isfinite(v.get<double>());
                      });
    if (!good)
      return error_response(
          400, "pose",
          "expected [x, y, theta] in metres and radians, found " + (p ? io::json_excerpt(*p) : std::string("nothing")));
    pose = {(*p)[0].get<double>(), (*p)[1].get<double>(), (*p)[2].get<double>()};
  }
  int index = -1;
  if (close) {
    const int placements = static_cast<int>(planner_.scenario().placements.size());
    const auto value = seconds_of(target);
    if (!value || *value != std::floor(*value) || *value < 0 || *value >= placements)
      return error_response(
          400, "placement",
          "expected a placement's index from 0 to " + std::to_string(placements - 1) + ", found '" + target + "'");
    index = static_cast<int>(*value);
  } else {
    index = planner_.scenario().robot_index(target);
    if (index < 0) return error_response(400, "robot", "the scenario has no robot '" + target + "'");
  }

  std::unique_lock<std::timed_mutex> guard(session_lock_, std::defer_lock);
  if (auto refused = hold_session(guard)) return *refused;
  const double clock = session_.clock();
  const double t = parsed.contains("t") ? parsed["t"].get<double>() : clock;
  if (!close && t < clock)
    return error_response(
        400, "t", "expected no earlier than the clock, " + seconds_text(clock) + " s; found " + seconds_text(t));
  core::StopCondition stop = core::StopCondition::after(limits_.request_time_limit);
  stop.cancelled_by(cancel_);
  try {
    if (what == "state") {
      session_.report(index, t, pose, stop);
    } else if (what == "down") {
      const json until = parsed.value("until", json(nullptr));
      session_.robot_down(index, t, until.is_null() ? std::nullopt : std::optional<double>(until.get<double>()), stop);
    } else if (what == "up") {
      session_.robot_up(index, t, stop);
    } else {
      session_.close(index, parsed["from"].get<double>(), parsed["until"].get<double>(), stop);
    }
  } catch (const UsageError& e) {
    std::string message = e.what();
    if (const auto colon = message.find(": "); message.rfind("Session::", 0) == 0 && colon != std::string::npos)
      message = message.substr(colon + 2);
    return error_response(400, close ? "placement" : "robot", message);
  }
  ++version_;
  publish();
  const int tasks = static_cast<int>(session_.plan().queried.size());
  // Every task's answer as published: a fleet reports many times a second
  // and a day's session holds hundreds of tasks, each answer the same until
  // the plan changes. Keys in the order ok() writes them.
  return {200, "{\"clock\":" + json_text(session_.clock()) + ",\"moved\":" + json_text(moved_answer(tasks)) +
                   ",\"tasks\":" + snapshot()->published->tasks_text + "}\n"};
}

Response PlanningService::post_advance(const std::string& body) {
  auto body_json = parsed_body(body);
  if (auto* refused = std::get_if<Response>(&body_json)) return *refused;
  const json& parsed = std::get<json>(body_json);
  if (!parsed.is_object() || !parsed.contains("now"))
    return error_response(400, "now", "missing; expected {\"now\": SECONDS}");
  for (const auto& [key, value] : parsed.items())
    if (key != "now") return error_response(400, key, "unknown key; expected only now");
  const json& now_value = parsed["now"];
  if (!now_value.is_number() || !std::isfinite(now_value.get<double>()))
    return error_response(400, "now", "expected a number of seconds, found " + io::json_excerpt(now_value));
  const double now = now_value.get<double>();
  if (now > scenario::ScenarioLimits::max_time)
    return error_response(400, "now",
                          "expected at most " + seconds_text(scenario::ScenarioLimits::max_time) + " s, found " +
                              io::json_excerpt(now_value));
  std::unique_lock<std::timed_mutex> guard(session_lock_, std::defer_lock);
  if (auto refused = hold_session(guard)) return *refused;
  if (now < session_.clock())
    return error_response(400, "now",
                          "expected no earlier than the clock, " + seconds_text(session_.clock()) + " s; found " +
                              io::json_excerpt(now_value));
  session_.advance(now);
  ++version_;
  publish();
  return ok({{"clock", session_.clock()}});
}

Response PlanningService::get_plan() const { return {200, snapshot()->published->plan_text}; }

Response PlanningService::get_robots(const std::optional<std::string>& t) const {
  const auto s = snapshot();
  double at = clock_now(*s);
  if (t) {
    const auto value = seconds_of(*t);
    if (!value || *value < 0 || *value > scenario::ScenarioLimits::max_time)
      return error_response(400, "t",
                            "expected a time from 0 to " + seconds_text(scenario::ScenarioLimits::max_time) +
                                " seconds, found '" + *t + "'");
    at = *value;
  }
  json robots = json::array();
  const Published& published = *s->published;
  const auto& schedule = published.plan.schedule;
  for (std::size_t r = 0; r < schedule.robots.size() && r < published.robot_names.size(); ++r) {
    const geometry::Pose2 p = schedule.robots[r].at(at);
    robots.push_back({{"robot", published.robot_names[r]}, {"pose", {p.x, p.y, p.theta}}});
  }
  return ok({{"t", at}, {"robots", robots}});
}

json PlanningService::moved_answer(int first) const {
  const std::lock_guard<std::mutex> guard(changes_lock_);
  const auto& queried = session_.plan().queried;
  json out = json::array();
  for (const auto& [task, was] : changes_.latest()) {
    if (task >= first || !was) continue;
    out.push_back(moved_json(queried[static_cast<std::size_t>(task)].name,
                             changes_.promises()[static_cast<std::size_t>(task)], was));
  }
  return out;
}

Response PlanningService::get_changes(const std::optional<std::string>& since) const {
  const std::lock_guard<std::mutex> guard(changes_lock_);  // before the snapshot's, as publish() takes them
  const auto s = snapshot();
  const long version = changes_.version();
  const auto value = since ? seconds_of(*since) : std::nullopt;
  if (!value || *value != std::floor(*value) || *value < 0 || *value > static_cast<double>(version))
    return error_response(400, "since",
                          "expected a version from 0 to " + std::to_string(version) + " (GET /version), found " +
                              (since ? "'" + *since + "'" : std::string("nothing")));
  const PlanChanges::Since changed = changes_.since(static_cast<long>(*value));
  json answer = {
      {"version", version}, {"since", static_cast<long>(*value)}, {"clock", clock_now(*s)}, {"reload", changed.reload}};
  if (changed.reload) {
    answer["message"] = "changes that old are no longer kept: GET /plan for the whole plan";
    return ok(answer);
  }
  json tasks = json::array();
  for (const auto& [task, was] : changed.tasks)
    tasks.push_back(moved_json(s->published->scenario.tasks.at(static_cast<std::size_t>(task)).name,
                               changes_.promises()[static_cast<std::size_t>(task)], was));
  json robots = json::array();
  for (const int r : changed.robots) robots.push_back(s->published->robot_names.at(static_cast<std::size_t>(r)));
  answer["tasks"] = std::move(tasks);
  answer["robots"] = std::move(robots);
  return ok(answer);
}

Response PlanningService::get_version() const {
  const auto s = snapshot();
  return ok({{"version", s->version}, {"clock", clock_now(*s)}, {"plan", s->published->version}});
}

Response PlanningService::get_viewer() const {
  const auto s = snapshot();
  const double clock = clock_now(*s);
  // Live: opens at the clock, follows it, and reloads when the plan changes
  // (not at each version: robots on time change nothing, many times a second).
  const std::string clock_text = core::exact_text(clock);  // as JSON and JavaScript read it
  render::PictureOptions options;
  const Published& published = *s->published;
  options.viewer_prelude = "<script>\n(function () {\n  const plan = " + std::to_string(published.version) +
                           ";\n  let clock = " + clock_text +
                           ";\n  if (!location.hash) location.hash = 't=" + clock_text +
                           "';\n  setInterval(async function () {\n    try {\n"
                           "      const v = await (await fetch('/version')).json();\n"
                           "      if (v.clock !== clock) { clock = v.clock; location.hash = 't=' + clock; }\n"
                           "      if (v.plan !== plan) location.reload();\n"
                           "    } catch (e) { /* the service stopped: stay as it was */ }\n"
                           "  }, 1000);\n})();\n</script>\n";
  return {200,
          render::plan_html(published.scenario, render::drawing_of(published.scenario, published.plan),
                            published.plan_text, "/plan", options),
          "text/html; charset=utf-8"};
}

}  // namespace itplan::service
