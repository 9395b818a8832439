// The planning service without a socket (service/PlanningService.hpp): what
// it refuses and why, that a refused request changes nothing, that reads
// are answered while a request plans, and that planning is bounded in time
// and stopped by its cancel token. The plan it serves is checked by the
// independent checker.
#include "support/Planning.hpp"

#include <itplan/core/Numbers.hpp>
#include <itplan/service/PlanningService.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <clocale>
#include <future>
#include <thread>
#include <tuple>

namespace itplan::test {
namespace {

using nlohmann::json;
using service::Request;
using service::Response;

// The river example's world, its own task dropped, served on port 8080.
struct Served {
  io::LoadedScenario loaded;
  std::unique_ptr<planner::Planner> planner;
  std::unique_ptr<service::PlanningService> service;

  explicit Served(service::ServiceLimits limits = {}, core::CancelToken cancel = {}) {
    loaded = io::load_scenario_text(example("river"), "river.yaml");
    planner = std::make_unique<planner::Planner>(loaded.scenario, loaded.free_spaces, 7);
    planner->build();
    service = std::make_unique<service::PlanningService>(*planner, 7, limits, cancel);
    service->set_policy({.port = 8080, .allowed_names = {"yard.example"}});
  }
  Response send(const std::string& method, const std::string& path, const std::string& body = "",
                std::vector<std::pair<std::string, std::string>> headers = {}) const {
    Request r{method, path, {}, {{"Host", "127.0.0.1:8080"}}, body};
    if (method == "POST") r.headers.push_back({"Content-Type", "application/json"});
    for (auto& h : headers) {
      std::erase_if(r.headers, [&](const auto& e) { return e.first == h.first; });
      r.headers.push_back(std::move(h));
    }
    return service->handle(r);
  }
  std::string plan() const { return send("GET", "/plan").body; }
};

json body_of(const Response& r) { return json::parse(r.body); }

const std::string kEast = R"({"name": "east", "start": [5, 30], "goal": [95, 30]})";

TEST(PlanningService, PostedTasksAreDeliveredAndThePlanChecks) {
  Served s;
  const Response posted = s.send("POST", "/tasks", kEast);
  ASSERT_EQ(posted.status, 200) << posted.body;
  const json answer = body_of(posted);
  EXPECT_EQ(answer["tasks"][0]["status"], "solved");
  EXPECT_GT(answer["tasks"][0]["delivered"].get<double>(), answer["tasks"][0]["pickup"].get<double>());
  EXPECT_FALSE(answer["tasks"][0].contains("message"));
  scenario::Scenario with_tasks = s.loaded.scenario;
  with_tasks.tasks = {{"east", {5, 30}, {95, 30}, 1.0, 0.0}};
  const CheckReport report = check_plan(with_tasks, s.loaded.free_spaces, json::parse(s.plan()));
  EXPECT_TRUE(report.ok()) << report.str();
  EXPECT_EQ(body_of(s.send("GET", "/version"))["version"], 1);
}

TEST(PlanningService, HostMustNameTheServiceItself) {
  Served s;
  for (const std::string host :
       {"127.0.0.1:8080", "localhost:8080", "[::1]:8080", "192.168.1.5:8080", "yard.example:8080", "LOCALHOST:8080"})
    EXPECT_EQ(s.send("GET", "/version", "", {{"Host", host}}).status, 200) << host;
  // DNS rebinding: a name that resolves to 127.0.0.1 but is the attacker's.
  for (const std::string host :
       {"evil.example:8080", "evil.example", "127.0.0.1:9999", "127.0.0.1", "localhost:80x", "[::1", ""}) {
    const Response r = s.send("GET", "/plan", "", {{"Host", host}});
    EXPECT_EQ(r.status, 403) << host;
    EXPECT_EQ(body_of(r)["field"], "Host");
  }
  Request none{"GET", "/plan", {}, {}, ""};
  EXPECT_EQ(s.service->handle(none).status, 400);
}

TEST(PlanningService, StateChangesFromAnotherSiteAreRefusedAndChangeNothing) {
  Served s;
  const std::string before = s.plan();
  const struct {
    std::vector<std::pair<std::string, std::string>> headers;
    int status;
    std::string field;
  } refused[] = {
      {{{"Origin", "http://evil.example"}}, 403, "Origin"},
      {{{"Origin", "null"}}, 403, "Origin"},
      {{{"Origin", "http://127.0.0.1:9999"}}, 403, "Origin"},
      {{{"Sec-Fetch-Site", "cross-site"}}, 403, "Sec-Fetch-Site"},
      // What a page may send without asking first (a CORS "simple request").
      {{{"Content-Type", "text/plain"}}, 415, "Content-Type"},
      {{{"Content-Type", "application/x-www-form-urlencoded"}}, 415, "Content-Type"},
      {{{"Content-Type", "multipart/form-data; boundary=x"}}, 415, "Content-Type"},
      {{{"Transfer-Encoding", "chunked"}}, 411, "Transfer-Encoding"},
      {{{"Content-Length", "999999999"}}, 413, "Content-Length"},
  };
  for (const auto& r : refused) {
    for (const std::string path : {"/tasks", "/advance"}) {
      const Response answer = s.send("POST", path, path == "/tasks" ? kEast : R"({"now": 5})", r.headers);
      EXPECT_EQ(answer.status, r.status) << path << " " << r.headers[0].first << ": " << r.headers[0].second;
      EXPECT_EQ(body_of(answer)["field"], r.field);
    }
  }
  EXPECT_EQ(s.plan(), before);
  // The service's own page, and JSON with its charset, are taken.
  EXPECT_EQ(s.send("POST", "/advance", R"({"now": 1})",
                   {{"Origin", "http://127.0.0.1:8080"},
                    {"Sec-Fetch-Site", "same-origin"},
                    {"Content-Type", "application/json; charset=utf-8"}})
                .status,
            200);
}

TEST(PlanningService, BadBodiesAreAnswered400NamingTheFieldAndChangeNothing) {
  Served s;
  ASSERT_EQ(s.send("POST", "/tasks", kEast).status, 200);
  const std::string before = s.plan();
  std::string deep =
      R"({"name": "deep", "start": )" + std::string(70000, '[') + std::string(70000, ']') + R"(, "goal": [95, 30]})";
  const struct {
    std::string body, field;
  } bad[] = {
      {deep, "start"},
      {R"({"name": "caf)" + std::string("\xff\xfe") + R"(", "start": [5, 30], "goal": [95, 30]})", "name"},
      {R"([{"name": "a", "start": [5, 30], "goal": [95, 30]}, {"name": "b)" + std::string("\xc3") +
           R"(", "start": [5, 30], "goal": [95, 30]}])",
       "[1].name"},
      {R"({"name": "twice", "start": [5, 30], "start": [6, 30], "goal": [95, 30]})", "start"},
      {R"({"name": "nul\u0000", "start": [5, 30], "goal": [95, 30]})", "name"},
      {R"({"name": "bell\u0007", "start": [5, 30], "goal": [95, 30]})", "name"},
      {R"({"name": "far", "start": [5, 30], "goal": [500, 30]})", "goal"},
      {R"({"name": "late", "start": [5, 30], "goal": [95, 30], "release": 1e300})", "release"},
      {R"({"name": "east", "start": [5, 30], "goal": [95, 30]})", "name"},
      {R"({"name": "x", "start": [5, 30], "goal": [95, 30], "colour": "red"})", "colour"},
      {R"([])", ""},
      {R"({"name": "x", "start": [5, 30)", ""},
  };
  for (const auto& b : bad) {
    const Response r = s.send("POST", "/tasks", b.body);
    EXPECT_EQ(r.status, 400) << b.body.substr(0, 80) << " -> " << r.body.substr(0, 300);
    ASSERT_NO_THROW(body_of(r)) << "not JSON: " << r.body.substr(0, 200);
    EXPECT_EQ(body_of(r)["field"], b.field) << r.body.substr(0, 300);
  }
  EXPECT_EQ(s.plan(), before);
}

TEST(PlanningService, ATaskInsideAnObstacleIsRefused) {
  Served s;
  // The river example's first obstacle spans [20, 25] x [20, 30]: nobody stands at its middle.
  const Response r =
      s.send("POST", "/tasks", R"({"name": "walled", "start": [22.5, 25], "goal": [95, 30], "radius": 0.5})");
  EXPECT_EQ(r.status, 400) << r.body;
  EXPECT_EQ(body_of(r)["field"], "start");
  EXPECT_NE(body_of(r)["error"].get<std::string>().find("no agent type can stand"), std::string::npos) << r.body;
}

TEST(PlanningService, TheClockMovesForwardWithinItsBound) {
  Served s;
  ASSERT_EQ(s.send("POST", "/advance", R"({"now": 20})").status, 200);
  for (const std::string body : {R"({"now": 1e300})", R"({"now": 1e9})", R"({"now": 19.5})", R"({"now": -1})",
                                 R"({"now": "soon"})", R"({"now": 20, "then": 30})", R"({"now": 20, "now": 30})"}) {
    const Response r = s.send("POST", "/advance", body);
    EXPECT_EQ(r.status, 400) << body << ": " << r.body;
  }
  EXPECT_EQ(body_of(s.send("GET", "/version"))["clock"], 20.0);
  // A release before the clock would count waiting that never was.
  const Response early = s.send("POST", "/tasks", R"({"name": "e", "start": [5, 30], "goal": [95, 30], "release": 3})");
  EXPECT_EQ(early.status, 400);
  EXPECT_EQ(body_of(early)["field"], "release");
  const Response later = s.send("POST", "/tasks", kEast);
  ASSERT_EQ(later.status, 200) << later.body;
  EXPECT_EQ(body_of(later)["tasks"][0]["release"], 20.0);
  EXPECT_GE(body_of(later)["tasks"][0]["pickup"].get<double>(), 20.0);
  Request robots{"GET", "/robots", {{"t", "5"}}, {{"Host", "127.0.0.1:8080"}}, ""};
  EXPECT_EQ(s.service->handle(robots).status, 200);
  robots.params["t"] = "1e300";
  EXPECT_EQ(s.service->handle(robots).status, 400);
}

TEST(PlanningService, TheViewersClockIsJavaScriptWhateverTheLocale) {
  Served s;
  ASSERT_EQ(s.send("POST", "/advance", R"({"now": 12.5})").status, 200);
  const char* was = std::setlocale(LC_ALL, nullptr);
  const std::string saved = was ? was : "C";
  if (!std::setlocale(LC_ALL, "de_DE.UTF-8")) GTEST_SKIP() << "no de_DE.UTF-8 locale (install-deps makes one)";
  const Response viewer = s.send("GET", "/");
  std::setlocale(LC_ALL, saved.c_str());
  EXPECT_NE(viewer.body.find("let clock = 12.5;"), std::string::npos) << viewer.body.substr(0, 400);
}

TEST(PlanningService, UnknownRoutesAndMethodsAreAnsweredInJson) {
  Served s;
  const Response missing = s.send("GET", "/nowhere");
  EXPECT_EQ(missing.status, 404);
  EXPECT_NE(body_of(missing)["error"].get<std::string>().find("POST /tasks"), std::string::npos);
  const Response wrong = s.send("DELETE", "/tasks");
  EXPECT_EQ(wrong.status, 405);
  EXPECT_EQ(wrong.headers.at(0).first, "Allow");
  EXPECT_EQ(s.send("POST", "/plan", "{}").status, 405);
}

TEST(PlanningService, ARequestHoldsAtMostItsCountOfTasks) {
  service::ServiceLimits limits;
  limits.max_tasks = 3;
  Served s(limits);
  json four = json::array();
  for (int i = 0; i < 4; ++i)
    four.push_back({{"name", "t" + std::to_string(i)}, {"start", {5, 30}}, {"goal", {95, 30}}});
  const std::string before = s.plan();
  EXPECT_EQ(s.send("POST", "/tasks", four.dump()).status, 413);
  EXPECT_EQ(s.plan(), before);
  four.erase(3);
  EXPECT_EQ(s.send("POST", "/tasks", four.dump()).status, 200);
}

TEST(PlanningService, PlanningPastTheRequestLimitAnswersTimeoutWithTheReason) {
  service::ServiceLimits limits;
  limits.request_time_limit = 1e-9;  // runs out at the first check
  Served s(limits);
  const Response r = s.send("POST", "/tasks", kEast);
  ASSERT_EQ(r.status, 200) << r.body;
  const json task = body_of(r)["tasks"][0];
  EXPECT_EQ(task["status"], "timeout");
  EXPECT_NE(task["message"].get<std::string>().find("--request-time-limit"), std::string::npos) << task;
}

TEST(PlanningService, ReadsAreAnsweredWhileARequestPlans) {
  Served s;
  json many = json::array();
  for (int i = 0; i < 40; ++i)
    many.push_back(
        {{"name", "p" + std::to_string(i)}, {"start", {5, 10.0 + (i % 40)}}, {"goal", {95, 10.0 + ((i * 7) % 40)}}});
  auto posting = std::async(std::launch::async, [&] { return s.send("POST", "/tasks", many.dump()); });
  // Reads while it plans, answered from the snapshot: the plan as it stood
  // (version 0) until the post publishes its own (1). Reads that waited for
  // the planning would all see 1.
  int answered_during = 0;
  long last = 0;
  while (posting.wait_for(std::chrono::milliseconds(0)) != std::future_status::ready) {
    const Response r = s.send("GET", "/version");
    ASSERT_EQ(r.status, 200);
    const long version = body_of(r)["version"];
    EXPECT_GE(version, last);
    EXPECT_LE(version, 1);
    last = version;
    answered_during += version == 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_EQ(posting.get().status, 200);
  EXPECT_GT(answered_during, 0) << "planning 40 tasks was quicker than one read";
  EXPECT_EQ(body_of(s.send("GET", "/version"))["version"], 1);
}

TEST(PlanningService, ACancelStopsPlanningUnderWayAndLaterStateChanges) {
  core::CancelToken cancel;
  Served s({}, cancel);
  json many = json::array();
  for (int i = 0; i < 60; ++i)
    many.push_back({{"name", "c" + std::to_string(i)}, {"start", {5, 5.0 + (i % 50)}}, {"goal", {95, 5.0 + (i % 50)}}});
  auto posting = std::async(std::launch::async, [&] { return s.send("POST", "/tasks", many.dump()); });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  cancel.cancel();
  ASSERT_EQ(posting.wait_for(std::chrono::seconds(5)), std::future_status::ready) << "planning did not stop";
  EXPECT_EQ(s.send("POST", "/advance", R"({"now": 5})").status, 503);
  EXPECT_EQ(s.send("GET", "/plan").status, 200);
}

// The delivery the service's answer gives the task.
double delivered_in(const json& answer, const std::string& task) {
  for (const auto& t : answer["tasks"])
    if (t["task"] == task) return t["delivered"].is_null() ? -1.0 : t["delivered"].get<double>();
  return -2.0;
}

TEST(PlanningService, RobotsReportedLateDownAndUpAndADockClosedMoveTheDeliveryAndThePlanChecks) {
  Served s;
  const json posted = body_of(s.send("POST", "/tasks", kEast));
  const double planned = posted["tasks"][0]["delivered"].get<double>();
  // truck1, whose payload it is, is down from 1 s to 31 s: it is delivered 30 s later.
  const Response down = s.send("POST", "/robots/truck1/down", R"({"t": 1, "until": 31})");
  ASSERT_EQ(down.status, 200) << down.body;
  EXPECT_NEAR(delivered_in(body_of(down), "east"), planned + 30.0, 1e-6);
  EXPECT_EQ(body_of(down)["clock"], 1.0);
  const Response up = s.send("POST", "/robots/truck1/up", R"({"t": 2})");
  ASSERT_EQ(up.status, 200) << up.body;
  // Where it was planned at 31 s, at 35 s: 4 s later again.
  geometry::Pose2 at;
  const json robots = body_of(s.service->get_robots("31"));
  for (const auto& robot : robots["robots"])
    if (robot["robot"] == "truck1") at = {robot["pose"][0], robot["pose"][1], robot["pose"][2]};
  const Response late =
      s.send("POST", "/robots/truck1/state", json{{"t", 35.0}, {"pose", {at.x, at.y, at.theta}}}.dump());
  ASSERT_EQ(late.status, 200) << late.body;
  EXPECT_NEAR(delivered_in(body_of(late), "east"), planned + 34.0, 0.3);
  const Response closed = s.send("POST", "/placements/1/close", R"({"from": 40, "until": 60})");
  ASSERT_EQ(closed.status, 200) << closed.body;
  EXPECT_GE(delivered_in(body_of(closed), "east"), delivered_in(body_of(late), "east"));
  EXPECT_EQ(body_of(s.send("GET", "/version"))["version"], 5);
  scenario::Scenario with_tasks = s.loaded.scenario;
  with_tasks.tasks = {{"east", {5, 30}, {95, 30}, 1.0, 0.0}};
  const CheckReport report = check_plan(with_tasks, s.loaded.free_spaces, json::parse(s.plan()));
  EXPECT_TRUE(report.ok()) << report.str();
}

json changes_since(const Served& s, const std::string& since) {
  const Response r = s.service->get_changes(since);
  EXPECT_EQ(r.status, 200) << r.body;
  return body_of(r);
}

TEST(PlanningService, APromiseThatMovesIsSaidInTheAnswerAndInTheChangesSinceAVersion) {
  Served s;
  const json posted = body_of(s.send("POST", "/tasks", kEast));
  EXPECT_TRUE(posted["moved"].empty());  // a new task moved no one
  const double planned = posted["tasks"][0]["delivered"].get<double>();
  // truck1 down from 1 s to 31 s: east's delivery moves, and the answer says so.
  const json down = body_of(s.send("POST", "/robots/truck1/down", R"({"t": 1, "until": 31})"));
  ASSERT_EQ(down["moved"].size(), 1u) << down.dump();
  EXPECT_EQ(down["moved"][0]["task"], "east");
  EXPECT_EQ(down["moved"][0]["was"]["delivered"], planned);
  EXPECT_NEAR(down["moved"][0]["delivered"].get<double>(), planned + 30.0, 1e-6);
  // Versions: 1 the task, 2 the breakdown.
  const json since1 = changes_since(s, "1");
  EXPECT_EQ(since1["version"], 2);
  EXPECT_FALSE(since1["reload"]);
  ASSERT_EQ(since1["tasks"].size(), 1u);
  EXPECT_EQ(since1["tasks"][0]["was"]["delivered"], planned);
  EXPECT_EQ(since1["tasks"][0]["delivered"], down["moved"][0]["delivered"]);
  EXPECT_NE(std::find(since1["robots"].begin(), since1["robots"].end(), "truck1"), since1["robots"].end());
  // From the start the task is new (nothing was); at the latest, nothing moved.
  const json since0 = changes_since(s, "0");
  ASSERT_EQ(since0["tasks"].size(), 1u);
  EXPECT_TRUE(since0["tasks"][0]["was"].is_null());
  const json since2 = changes_since(s, "2");
  EXPECT_TRUE(since2["tasks"].empty());
  EXPECT_TRUE(since2["robots"].empty());
  // A version that is not one is 400, naming `since`.
  for (const std::optional<std::string> bad : {std::optional<std::string>("3"), std::optional<std::string>("1.5"),
                                               std::optional<std::string>("x"), std::optional<std::string>()}) {
    const Response r = s.service->get_changes(bad);
    EXPECT_EQ(r.status, 400) << r.body;
    EXPECT_EQ(body_of(r)["field"], "since") << r.body;
  }
  // Over the route, with the query.
  Request r{"GET", "/changes", {{"since", "1"}}, {{"Host", "127.0.0.1:8080"}}, ""};
  EXPECT_EQ(body_of(s.service->handle(r))["tasks"], since1["tasks"]);
}

TEST(PlanChanges, KeepsTheLatestVersionsAndForgetsWhatMovedBack) {
  service::PlanChanges changes(2);
  const service::Promise a{"solved", 10.0, 50.0}, b{"solved", 10.0, 80.0};
  changes.record(0, {}, {});
  changes.record(1, {a}, {0});
  changes.record(2, {b}, {1});
  changes.record(3, {a}, {});            // back as it was at 1
  EXPECT_TRUE(changes.since(0).reload);  // version 1's change is no longer kept
  const auto since1 = changes.since(1);
  EXPECT_FALSE(since1.reload);
  EXPECT_TRUE(since1.tasks.empty());  // moved and moved back
  EXPECT_EQ(since1.robots, (std::vector<int>{1}));
  const auto since2 = changes.since(2);
  ASSERT_EQ(since2.tasks.size(), 1u);
  EXPECT_EQ(*since2.tasks[0].second, b);
  EXPECT_TRUE(changes.since(3).tasks.empty());
  EXPECT_FALSE(changes.since(3).reload);
  // Versions that changed nothing push out none of the changes kept.
  for (long v = 4; v < 100; ++v) changes.record_same(v);
  EXPECT_EQ(changes.version(), 99);
  EXPECT_FALSE(changes.since(1).reload);
  EXPECT_EQ(changes.since(1).robots, (std::vector<int>{1}));
  EXPECT_TRUE(changes.latest().empty());
}

TEST(PlanningService, ARobotReportedOnTimeIsAVersionOfTheSamePlan) {
  Served s;
  ASSERT_EQ(s.send("POST", "/tasks", kEast).status, 200);
  const json before = body_of(s.send("GET", "/version"));
  const std::string plan = s.plan();
  // Where the plan has truck1 at `planned`, reported at `t`.
  const auto report_at = [&](double t, double planned) {
    const json robots = body_of(s.service->get_robots(core::exact_text(planned)));
    geometry::Pose2 p;
    for (const auto& robot : robots["robots"])
      if (robot["robot"] == "truck1") p = {robot["pose"][0], robot["pose"][1], robot["pose"][2]};
    return s.send("POST", "/robots/truck1/state", json{{"t", t}, {"pose", {p.x, p.y, p.theta}}}.dump());
  };
  const Response r = report_at(12.0, 12.0);
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.body, json::parse(r.body).dump() + "\n");  // written as every other answer is
  EXPECT_TRUE(body_of(r)["moved"].empty());
  const json after = body_of(s.send("GET", "/version"));
  EXPECT_EQ(after["version"], before["version"].get<long>() + 1);
  EXPECT_EQ(after["plan"], before["plan"]);  // what the live viewer reloads at
  EXPECT_EQ(after["clock"], 12.0);
  EXPECT_EQ(s.plan(), plan);
  const json changed = changes_since(s, std::to_string(before["version"].get<long>()));
  EXPECT_TRUE(changed["tasks"].empty());
  EXPECT_TRUE(changed["robots"].empty());
  // Reported 0.5 s late while it drives: within serve's tolerance of 1 s,
  // the same plan; 3 s late is a new one.
  const auto report = [&](double t, double planned) {
    const Response answer = report_at(t, planned);
    EXPECT_EQ(answer.status, 200) << answer.body;
    return body_of(s.send("GET", "/version"))["plan"].get<long>();
  };
  EXPECT_EQ(report(32.0, 31.5), before["plan"]);
  EXPECT_GT(report(35.0, 32.0), before["plan"]);
}

TEST(PlanningService, BadFaultReportsAreAnswered400NamingTheFieldAndChangeNothing) {
  Served s;
  ASSERT_EQ(s.send("POST", "/tasks", kEast).status, 200);
  ASSERT_EQ(s.send("POST", "/advance", R"({"now": 10})").status, 200);
  const std::string before = s.plan();
  const auto version = body_of(s.send("GET", "/version"))["version"];
  const std::vector<std::tuple<std::string, std::string, std::string>> bad = {
      {"/robots/nobody/down", R"({"t": 11})", "robot"},
      {"/robots/truck1/down", R"({"t": 5})", "t"},                    // before the clock
      {"/robots/truck1/down", R"({"t": 12, "until": 11})", "robot"},  // ends before it begins
      {"/robots/truck1/down", R"({"t": "soon"})", "t"},
      {"/robots/truck1/down", R"({"t": 11, "why": "flat tyre"})", "why"},
      {"/robots/truck1/down", R"([11])", ""},
      {"/robots/truck1/up", R"({"t": 11})", "robot"},  // not down
      {"/robots/truck1/state", R"({"t": 11, "pose": [1, 2]})", "pose"},
      {"/robots/truck1/state", R"({"t": 11})", "pose"},
      {"/robots/truck1/state", R"({"t": 11, "pose": [99, 59, 0]})", "robot"},  // nowhere near its way
      {"/placements/7/close", R"({"from": 0, "until": 20})", "placement"},
      {"/placements/x/close", R"({"from": 0, "until": 20})", "placement"},
      {"/placements/0/close", R"({"from": 30, "until": 20})", "placement"},
      {"/placements/0/close", R"({"until": 20})", "from"},
      {"/robots/truck1/down", R"({"t": 11)", ""},
  };
  for (const auto& [path, body, field] : bad) {
    const Response r = s.send("POST", path, body);
    EXPECT_EQ(r.status, 400) << path << " " << body << ": " << r.body;
    if (r.status == 400) {
      EXPECT_EQ(body_of(r)["field"], field) << path << " " << body << ": " << r.body;
    }
  }
  EXPECT_EQ(s.plan(), before);
  EXPECT_EQ(body_of(s.send("GET", "/version"))["version"], version);
  // The routes take POST only.
  const Response get = s.send("GET", "/robots/truck1/down");
  EXPECT_EQ(get.status, 405);
  EXPECT_EQ(s.send("POST", "/robots/truck1/fly", "{}").status, 404);
}

}  // namespace
}  // namespace itplan::test
