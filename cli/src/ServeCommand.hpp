// `itplan serve SCENARIO [--port N] [--host 127.0.0.1] [--seed S] [--realtime] ...`:
// the planning service (service/PlanningService.hpp) over HTTP with
// cpp-httplib (Debian's libcpp-httplib-dev: small, threaded, and JSON
// bodies are all the service needs; Boost.Beast would need the asynchronous
// plumbing written here), bounded by GuardedHttpServer. Binds 127.0.0.1
// unless another host is asked for; SIGTERM or SIGINT stop it within a
// second (exit 0), planning under way included; it writes no files.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace itplan::cli {

struct ServeOptions {
  std::string scenario;
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: any free port (printed)
  std::optional<std::uint64_t> seed;
  bool realtime = false;                // the clock follows the wall clock
  std::vector<std::string> allow_host;  // Host names taken besides addresses and localhost
  double request_time_limit = 10.0;     // seconds of planning a request
  double late_tolerance = 1.0;          // seconds a state report may be late and count as on time
  double read_timeout = 10.0;           // seconds to read a whole request
  int max_tasks = 64;                   // a POST /tasks
};

void add_serve_command(CLI::App& app, std::function<int()>& run);
int run_serve(const ServeOptions& options);

}  // namespace itplan::cli
