// `itplan serve` against what a hostile page or client does: requests from
// another site, bodies of unknown or huge length, clients that trickle, a
// stop while planning, and many clients at once with bad bodies among good
// ones. The service is started on 127.0.0.1 by the test and stopped by it.
#include "support/ServeProcess.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <atomic>
#include <fstream>
#include <mutex>

namespace itplan::test {
namespace {

using Clock = std::chrono::steady_clock;

// A raw TCP connection to 127.0.0.1:port.
class Connection {
 public:
  explicit Connection(int port) {
    fd_ = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) close_now();
  }
  ~Connection() { close_now(); }
  bool open() const { return fd_ >= 0; }
  bool send_text(const std::string& text) {
    return fd_ >= 0 && ::send(fd_, text.data(), text.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(text.size());
  }
  // Everything until the server closes, or `limit` passes.
  std::string answer(std::chrono::milliseconds limit) {
    std::string out;
    const auto until = Clock::now() + limit;
    while (fd_ >= 0 && Clock::now() < until) {
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, 50) <= 0) continue;
      char buffer[65536];
      const ssize_t n = recv(fd_, buffer, sizeof buffer, 0);
      if (n <= 0) {
        closed_ = true;
        break;
      }
      out.append(buffer, static_cast<std::size_t>(n));
    }
    return out;
  }
  bool closed_by_server() const { return closed_; }
  void close_now() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_ = -1;
  bool closed_ = false;
};

int status_line_code(const std::string& answer) {
  return answer.starts_with("HTTP/1.1 ") && answer.size() >= 12 ? std::atoi(answer.substr(9, 3).c_str()) : -1;
}

std::string request(const Service& s, const std::string& method, const std::string& path, const std::string& body,
                    const std::string& extra_headers = "") {
  return method + " " + path + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(s.port()) +
         "\r\nContent-Type: application/json\r\nContent-Length: " + std::to_string(body.size()) + "\r\n" +
         extra_headers + "\r\n" + body;
}

long resident_kib(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.starts_with("VmRSS:")) return std::atol(line.c_str() + 6);
  return -1;
}

TEST(CliServeHardening, APageOfAnotherSiteNeitherChangesNorReadsThePlan) {
  Service s(kExamples + "river.yaml");
  ASSERT_GT(s.port(), 0);
  const std::string task = R"({"name": "east", "start": [5, 30], "goal": [95, 30]})";
  const std::string body = write_temp("east.json", task);
  // A form or text/plain post needs no CORS preflight: refused for its type.
  for (const std::string type : {"text/plain", "application/x-www-form-urlencoded"}) {
    const Reply r = curl("-X POST -H 'Content-Type: " + type + "' --data-binary @" + body + " " + s.url("/tasks"));
    EXPECT_EQ(r.status, 415) << type << ": " << r.body;
  }
  const Reply foreign = curl(
      "-X POST -H 'Content-Type: application/json' -H 'Origin: http://evil.example' "
      "--data-binary @" +
      body + " " + s.url("/tasks"));
  EXPECT_EQ(foreign.status, 403) << foreign.body;
  // DNS rebinding: the page's own name, resolved to 127.0.0.1.
  const Reply rebound = curl("-H 'Host: evil.example:" + std::to_string(s.port()) + "' " + s.url("/plan"));
  EXPECT_EQ(rebound.status, 403) << rebound.body;
  EXPECT_EQ(nlohmann::json::parse(curl(s.url("/version")).body)["version"], 0);
  // Unknown routes answer JSON.
  const Reply missing = curl(s.url("/nope"));
  EXPECT_EQ(missing.status, 404);
  EXPECT_TRUE(nlohmann::json::parse(missing.body, nullptr, false).is_object()) << missing.body;
  EXPECT_EQ(s.stop(), 0);
  // The scenario's own task is not served, and the service says so (unless -q).
  const CommandRun told =
      run_command("timeout -s TERM 5 " + std::string(itplan_exe()) + " serve " + kExamples + "river.yaml --port 0");
  EXPECT_NE(told.err.find("the scenario's 1 task is not served"), std::string::npos) << told.err;
}

TEST(CliServeHardening, ABodyOfUnknownLengthIsRefusedUnreadAndMemoryStaysBounded) {
  Service s(kExamples + "river.yaml");
  ASSERT_GT(s.port(), 0);
  const long before = resident_kib(s.pid());
  Connection c(s.port());
  ASSERT_TRUE(c.open());
  ASSERT_TRUE(c.send_text("POST /tasks HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(s.port()) +
                          "\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n"));
  // Chunks of 1 MiB for as long as the server takes them (it stops at once).
  const std::string chunk = "100000\r\n" + std::string(1 << 20, ' ') + "\r\n";
  int sent = 0;
  while (sent < 100 && c.send_text(chunk)) ++sent;
  const std::string answer = c.answer(std::chrono::seconds(5));
  EXPECT_EQ(status_line_code(answer), 411) << answer.substr(0, 200);
  EXPECT_LT(sent, 100) << "the server read 100 MiB of a body it refused";
  EXPECT_LT(resident_kib(s.pid()) - before, 64 * 1024) << "the process grew by more than 64 MiB";
  // A Content-Length over the limit is refused before the body.
  Connection big(s.port());
  ASSERT_TRUE(big.send_text("POST /tasks HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(s.port()) +
                            "\r\nContent-Type: application/json\r\nContent-Length: 2000000000\r\n\r\n"));
  EXPECT_EQ(status_line_code(big.answer(std::chrono::seconds(5))), 413);
  EXPECT_EQ(s.stop(), 0);
}

TEST(CliServeHardening, ClientsThatTrickleNeitherStarveOthersNorStayBeyondTheReadTimeout) {
  Service s(kExamples + "river.yaml", {"--read-timeout", "5"});
  ASSERT_GT(s.port(), 0);
  // Twice as many tricklers as httplib's own pool had workers.
  std::vector<std::unique_ptr<Connection>> tricklers;
  for (int i = 0; i < 16; ++i) {
    tricklers.push_back(std::make_unique<Connection>(s.port()));
    ASSERT_TRUE(tricklers.back()->send_text("GET /plan HTTP/1.1\r\n"));
  }
  std::atomic<bool> trickling{true};
  std::thread feeder([&] {
    for (int k = 0; k < 14 && trickling; ++k) {  // 7 s: beyond the read timeout
      for (auto& t : tricklers) t->send_text("X-Slow-" + std::to_string(k) + ": 1\r\n");
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
  });
  // Others are answered meanwhile.
  const auto asked = Clock::now();
  const Reply version = curl("--max-time 5 " + s.url("/version"));
  const double waited = std::chrono::duration<double>(Clock::now() - asked).count();
  EXPECT_EQ(version.status, 200);
  EXPECT_LT(waited, 2.5) << "a read waited for the tricklers";
  // Each trickler is closed once its 5 s are up, though it still sends.
  const auto started = Clock::now();
  int closed = 0;
  for (auto& t : tricklers) {
    const std::string answer = t->answer(std::chrono::seconds(9));
    closed += t->closed_by_server();
    EXPECT_TRUE(answer.empty() || status_line_code(answer) >= 400) << answer.substr(0, 100);
  }
  trickling = false;
  feeder.join();
  EXPECT_EQ(closed, 16);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - started).count(), 9.0);
  EXPECT_EQ(s.stop(), 0);
}

TEST(CliServeHardening, SigtermStopsItWhilePlanningWithinSeconds) {
  Service s(kExamples + "river.yaml", {"--request-time-limit", "600"});
  ASSERT_GT(s.port(), 0);
  nlohmann::json many = nlohmann::json::array();
  for (int i = 0; i < 64; ++i)
    many.push_back({{"name", "p" + std::to_string(i)}, {"start", {5, 5.0 + (i % 50)}}, {"goal", {95, 5.0 + (i % 50)}}});
  Connection c(s.port());
  ASSERT_TRUE(c.send_text(request(s, "POST", "/tasks", many.dump())));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto signalled = Clock::now();
  EXPECT_EQ(s.stop(), 0);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - signalled).count(), 5.0);
}

TEST(CliServeHardening, AnIpv6HostIsPrintedInBracketsAndOtherHostsAreWarnedOf) {
  {
    Service v6(kExamples + "river.yaml", {"--host", "::1"});
    if (v6.port() < 0) GTEST_SKIP() << "no IPv6 loopback here: " << v6.err();
    EXPECT_EQ(v6.host(), "[::1]");
    const Reply r = curl("-g 'http://[::1]:" + std::to_string(v6.port()) + "/version'");
    EXPECT_EQ(r.status, 200) << r.body;
    EXPECT_EQ(v6.err().find("warning"), std::string::npos) << v6.err();
  }
  Service every(kExamples + "river.yaml", {"--host", "0.0.0.0"});
  ASSERT_GT(every.port(), 0);
  EXPECT_NE(every.err().find("no authentication"), std::string::npos) << every.err();
  const CommandRun busy = itplan("serve " + kExamples + "river.yaml --port " + std::to_string(every.port()));
  EXPECT_EQ(busy.status, 2);
  EXPECT_NE(busy.err.find("in use"), std::string::npos) << busy.err;
}

// Many clients at once, bad bodies among good ones: every bad one is 400,
// every good one planned, the plan holds the good ones only; the p99 of
// GET /plan is printed (bench/ reports it against a baseline).
TEST(CliServeHardening, ManyClientsWithBadBodiesAmongGoodOnesAreEachAnsweredRightly) {
  Service s(kExamples + "river.yaml");
  ASSERT_GT(s.port(), 0);
  const std::vector<std::string> bad_bodies = {
      R"({"name": "x", "start": )" + std::string(5000, '[') + std::string(5000, ']') + "}",
      "{\"name\": \"\xff\", \"start\": [5, 30], \"goal\": [95, 30]}",
      R"({"name": "d", "start": [5, 30], "start": [5, 31], "goal": [95, 30]})",
      R"({"name": "far", "start": [5, 30], "goal": [500, 30]})",
      R"({"name": "walled", "start": [22.5, 25], "goal": [95, 30], "radius": 0.5})",
      "not json"};
  constexpr int kClients = 64;
  std::mutex m;
  std::vector<double> plan_ms;
  std::vector<std::string> wrong;
  std::vector<std::thread> clients;
  for (int i = 0; i < kClients; ++i)
    clients.emplace_back([&, i] {
      const auto note = [&](const std::string& what) {
        const std::lock_guard<std::mutex> g(m);
        wrong.push_back(what);
      };
      for (int k = 0; k < 4; ++k) {
        Connection c(s.port());
        const auto t0 = Clock::now();
        c.send_text(request(s, "GET", "/plan", ""));
        const std::string answer = c.answer(std::chrono::seconds(30));
        const std::lock_guard<std::mutex> g(m);
        plan_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        if (status_line_code(answer) != 200) wrong.push_back("GET /plan: " + answer.substr(0, 60));
      }
      Connection bad(s.port());
      bad.send_text(request(s, "POST", "/tasks", bad_bodies[i % bad_bodies.size()]));
      const std::string refused = bad.answer(std::chrono::seconds(60));
      if (status_line_code(refused) != 400) note("bad body " + std::to_string(i) + ": " + refused.substr(0, 80));
      if (i % 8 == 0) {  // eight good tasks, each its own name
        Connection good(s.port());
        const nlohmann::json task = {{"name", "good" + std::to_string(i)}, {"start", {5, 30}}, {"goal", {95, 30}}};
        good.send_text(request(s, "POST", "/tasks", task.dump()));
        const std::string taken = good.answer(std::chrono::seconds(60));
        if (status_line_code(taken) != 200) note("good task " + std::to_string(i) + ": " + taken.substr(0, 80));
      }
    });
  for (auto& c : clients) c.join();
  EXPECT_TRUE(wrong.empty()) << wrong.size() << " wrong, the first: " << wrong.front();
  const nlohmann::json plan = nlohmann::json::parse(curl(s.url("/plan")).body);
  std::vector<std::string> names;
  for (const auto& t : plan["tasks"]) names.push_back(t["task"]);
  std::sort(names.begin(), names.end());
  std::vector<std::string> expected;
  for (int i = 0; i < kClients; i += 8) expected.push_back("good" + std::to_string(i));
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(names, expected);
  std::sort(plan_ms.begin(), plan_ms.end());
  std::cout << "GET /plan under " << kClients << " clients: p50 " << plan_ms[plan_ms.size() / 2] << " ms, p99 "
            << plan_ms[plan_ms.size() * 99 / 100] << " ms, max " << plan_ms.back() << " ms\n";
  EXPECT_EQ(s.stop(), 0);
}

}  // namespace
}  // namespace itplan::test
