// `itplan serve` as a client meets it: started on 127.0.0.1 by the test,
// spoken to with curl, stopped by SIGTERM, all bounded in time. The plan it
// serves is read back and checked by the independent checker.
#include "support/Command.hpp"
#include "support/PlanChecker.hpp"
#include "support/PlanJson.hpp"
#include "support/ServeProcess.hpp"

#include <itplan/io/ScenarioLoader.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <regex>
#include <thread>

namespace itplan::test {
namespace {

TEST(CliServe, TasksPostedAreDeliveredAndTheServedPlanChecks) {
  const std::string river = kExamples + "river.yaml";
  Service service(river);
  ASSERT_GT(service.port(), 0) << "the service did not say where it listens";
  const Reply first = post(service, "/tasks", R"({"name": "east", "start": [5, 30], "goal": [95, 30]})");
  ASSERT_EQ(first.status, 200) << first.body;
  const nlohmann::json answer = nlohmann::json::parse(first.body);
  ASSERT_EQ(answer["tasks"].size(), 1u);
  EXPECT_EQ(answer["tasks"][0]["status"], "solved");
  EXPECT_GT(answer["tasks"][0]["delivered"].get<double>(), answer["tasks"][0]["pickup"].get<double>());

  // The clock moves; a payload posted now is picked up no earlier.
  const Reply advanced = post(service, "/advance", R"({"now": 20})");
  ASSERT_EQ(advanced.status, 200) << advanced.body;
  EXPECT_EQ(nlohmann::json::parse(advanced.body)["clock"], 20.0);
  const Reply second = post(service, "/tasks", R"([{"name": "west", "start": [95, 20], "goal": [5, 20]}])");
  ASSERT_EQ(second.status, 200) << second.body;
  EXPECT_GE(nlohmann::json::parse(second.body)["tasks"][0]["pickup"].get<double>(), 20.0);

  // Bad requests: 400 naming the field, and nothing changed.
  const Reply plan_before = curl(service.url("/plan"));
  ASSERT_EQ(plan_before.status, 200);
  const struct {
    std::string path, body, field;
  } bad[] = {{"/tasks", R"({"name": "far", "start": [5, 30], "goal": [500, 30]})", "goal"},
             {"/tasks", R"({"name": "east", "start": [5, 30], "goal": [95, 30]})", "name"},
             {"/tasks",
              R"([{"name": "ok", "start": [5, 30], "goal": [95, 30]}, {"name": "no", "start": [5], "goal": [9, 9]}])",
              "[1].start"},
             {"/tasks", R"({"name": "x", "start": [5, 30], "goal": [95, 30], "colour": "red"})", "colour"},
             {"/tasks", "not json", ""},
             {"/tasks", R"({"name": "big", "start": [1e999, 30], "goal": [95, 30]})", ""},
             {"/advance", R"({"now": 5})", "now"},
             {"/advance", R"({"later": 5})", "now"}};
  for (const auto& b : bad) {
    const Reply r = post(service, b.path, b.body);
    EXPECT_EQ(r.status, 400) << b.body << " -> " << r.body;
    const nlohmann::json error = nlohmann::json::parse(r.body, nullptr, false);
    ASSERT_TRUE(error.is_object()) << r.body;
    EXPECT_EQ(error["field"], b.field) << r.body;
    EXPECT_FALSE(error["error"].get<std::string>().empty());
  }
  const Reply robots_bad = curl("'" + service.url("/robots?t=soon") + "'");
  EXPECT_EQ(robots_bad.status, 400);
  const Reply plan_after = curl(service.url("/plan"));
  EXPECT_EQ(untimed(nlohmann::json::parse(plan_after.body)), untimed(nlohmann::json::parse(plan_before.body)));

  // GET /robots says where the plan has them.
  const nlohmann::json plan = nlohmann::json::parse(plan_after.body);
  const nlohmann::json robots = nlohmann::json::parse(curl("'" + service.url("/robots?t=12.5") + "'").body);
  ASSERT_EQ(robots["robots"].size(), plan["schedule"]["robots"].size());
  EXPECT_EQ(robots["t"], 12.5);

  // What happens, over HTTP: a robot down, and a bad report refused.
  const Reply down = post(service, "/robots/truck2/down", R"({"t": 21, "until": 40})");
  EXPECT_EQ(down.status, 200) << down.body;
  EXPECT_EQ(nlohmann::json::parse(down.body)["tasks"].size(), 2u);  // every task, as it now stands
  const Reply plan_before_fault = curl(service.url("/plan"));
  const Reply bad_down = post(service, "/robots/truck9/down", R"({"t": 22})");
  EXPECT_EQ(bad_down.status, 400) << bad_down.body;
  EXPECT_EQ(curl(service.url("/plan")).body, plan_before_fault.body);

  // Concurrent clients are served one at a time: every task lands.
  std::vector<std::thread> clients;
  std::vector<int> statuses(4, 0);
  for (int i = 0; i < 4; ++i)
    clients.emplace_back([&, i] {
      const std::string name = "c" + std::to_string(i);
      // Each client its own process and pipe (run_command's files are shared).
      const std::string command =
          "curl -s -o /dev/null -w '%{http_code}' --max-time 120 -X POST -H 'Content-Type: application/json' "
          "--data '{\"name\": \"" +
          name + "\", \"start\": [" + std::to_string(8 + 2 * i) + ", 40], \"goal\": [92, 45]}' " +
          service.url("/tasks");
      FILE* pipe = popen(command.c_str(), "r");
      if (!pipe) return;
      char code[8] = {};
      const std::size_t n = fread(code, 1, 3, pipe);
      pclose(pipe);
      statuses[i] = status_of(std::string(code, n));
    });
  for (auto& c : clients) c.join();
  for (const int s : statuses) EXPECT_EQ(s, 200);

  // The plan served, checked: every payload delivered, no collision.
  const nlohmann::json final_plan = nlohmann::json::parse(curl(service.url("/plan")).body);
  io::LoadedScenario loaded = io::load_scenario_file(river);
  loaded.scenario.tasks.clear();
  for (const auto& t : final_plan["tasks"]) {
    // The tasks' points, from the requests above.
    const std::string name = t["task"];
    scenario::Task task{name, {5, 30}, {95, 30}, 1.0, t["release"].get<double>()};
    if (name == "west") task.start = {95, 20}, task.goal = {5, 20};
    if (name[0] == 'c') task.start = {8.0 + 2 * (name[1] - '0'), 40}, task.goal = {92, 45};
    loaded.scenario.tasks.push_back(task);
  }
  ASSERT_EQ(loaded.scenario.tasks.size(), 6u);
  for (const auto& t : final_plan["tasks"]) EXPECT_EQ(t["status"], "solved") << t.dump();
  const CheckReport report = check_plan(loaded.scenario, loaded.free_spaces, final_plan);
  EXPECT_TRUE(report.ok()) << report.str();

  EXPECT_EQ(service.stop(), 0) << "SIGTERM should stop it cleanly";
}

TEST(CliServe, ItListensOn127001ByDefaultAndRefusesABusyPort) {
  Service first(kExamples + "river.yaml");
  ASSERT_GT(first.port(), 0);
  const CommandRun busy = itplan("serve " + kExamples + "river.yaml --port " + std::to_string(first.port()));
  EXPECT_EQ(busy.status, 2);
  EXPECT_NE(busy.err.find("cannot listen on 127.0.0.1:" + std::to_string(first.port())), std::string::npos) << busy.err;
  EXPECT_EQ(first.stop(), 0);
}

TEST(CliServe, WithRealtimeTheClockFollowsTheWallClock) {
  Service service(kExamples + "river.yaml", {"--realtime"});
  ASSERT_GT(service.port(), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const Reply posted = post(service, "/tasks", R"({"name": "east", "start": [5, 30], "goal": [95, 30]})");
  ASSERT_EQ(posted.status, 200) << posted.body;
  const nlohmann::json answer = nlohmann::json::parse(posted.body);
  EXPECT_GE(answer["clock"].get<double>(), 1.5);
  // Released at the clock it arrived at, and picked up no earlier.
  EXPECT_EQ(answer["tasks"][0]["release"], answer["clock"]);
  EXPECT_GE(answer["tasks"][0]["pickup"].get<double>(), answer["clock"].get<double>());
  EXPECT_EQ(service.stop(), 0);
}

}  // namespace
}  // namespace itplan::test
