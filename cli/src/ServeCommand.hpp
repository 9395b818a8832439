// `itplan serve SCENARIO [--port N] [--host 127.0.0.1] [--seed S] [--realtime]`:
// the planning service (PlanningService.hpp) over HTTP with cpp-httplib
// (Debian's libcpp-httplib-dev: small, threaded, and JSON bodies are all
// the service needs; Boost.Beast would need the asynchronous plumbing
// written here). Binds 127.0.0.1 unless another host is asked for; SIGTERM
// or SIGINT stop it cleanly (exit 0); it writes no files.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace itplan::cli {

struct ServeOptions {
  std::string scenario;
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: any free port (printed)
  std::optional<std::uint64_t> seed;
  bool realtime = false;  // the clock follows the wall clock
};

void add_serve_command(CLI::App& app, std::function<int()>& run);
int run_serve(const ServeOptions& options);

}  // namespace itplan::cli
