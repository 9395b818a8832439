#include "ServeCommand.hpp"

#include "BadInput.hpp"
#include "ExitStatus.hpp"
#include "OptionChecks.hpp"
#include "Placing.hpp"
#include "PlanningService.hpp"

#include <itplan/run/Run.hpp>

#include <httplib.h>
#include <pthread.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

namespace itplan::cli {
namespace {

// Request bodies beyond this are refused (413) rather than read.
constexpr std::size_t kMaxBody = 16u << 20;

void reply(httplib::Response& res, const ServiceResponse& r) {
  res.status = r.status;
  res.set_content(r.body, r.content_type.c_str());
}

// Waits for SIGTERM or SIGINT (blocked in every other thread) and then
// stops what `stop` stops, until `done`.
class SignalStop {
 public:
  SignalStop() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGTERM);
    sigaddset(&set_, SIGINT);
    pthread_sigmask(SIG_BLOCK, &set_, nullptr);
  }
  void start(std::function<void()> stop) {
    thread_ = std::thread([this, stop = std::move(stop)] {
      int signal = 0;
      sigwait(&set_, &signal);
      signalled_ = !done_;
      while (!done_) {
        stop();
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    });
  }
  bool signalled() const { return signalled_; }
  ~SignalStop() {
    done_ = true;
    if (thread_.joinable()) {
      pthread_kill(thread_.native_handle(), SIGTERM);  // ends its wait, if it still waits
      thread_.join();
    }
  }

 private:
  sigset_t set_;
  std::thread thread_;
  std::atomic<bool> done_{false};
  std::atomic<bool> signalled_{false};
};

}  // namespace

void add_serve_command(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<ServeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "serve", "The planning service: an online session behind a JSON HTTP API, with the live viewer at /");
  cmd->add_option("SCENARIO", options->scenario, "Scenario file (YAML, FORMATS version 1)")->required();
  cmd->add_option("--host", options->host, "Address to listen on (another than 127.0.0.1 only when asked)")
      ->capture_default_str();
  cmd->add_option("--port", options->port, "Port to listen on; 0: any free one (printed)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed (default: the scenario's seed, else 1)")->check(seed_check());
  cmd->add_flag("--realtime", options->realtime,
                "The clock follows the wall clock (seconds since the service started) instead of POST /advance");
  cmd->callback([options, &run] { run = [options] { return run_serve(*options); }; });
}

int run_serve(const ServeOptions& options) {
  SignalStop signals;  // before any thread starts, so that all inherit the mask
  std::optional<io::LoadedScenario> maybe = load_or_report(options.scenario);
  if (!maybe) return kBadInput;
  httplib::Server server;
  core::CancelToken cancel;
  signals.start([&] {
    cancel.cancel();
    server.stop();
  });
  run::RunOptions run_options;
  run_options.seed = options.seed;
  run_options.stop.cancelled_by(cancel);
  int status = kSolved;
  std::optional<run::RunResult> maybe_built = build_or_report(*maybe, run_options, status);
  if (!maybe_built) return status;
  run::RunResult& built = *maybe_built;
  if (!built.planner || built.built != planner::Status::solved) return signals.signalled() ? kSolved : kTimeout;
  PlanningService service(*built.planner, built.seed);
  if (options.realtime) {
    const auto start = std::chrono::steady_clock::now();
    service.set_clock_source(
        [start] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); });
  }

  server.set_payload_max_length(kMaxBody);
  // Reuse an address just released, but never share a port another process
  // listens on (the library's default adds SO_REUSEPORT, which would).
  server.set_socket_options([](socket_t sock) {
    const int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  server.Post("/tasks", [&](const httplib::Request& q, httplib::Response& r) { reply(r, service.post_tasks(q.body)); });
  server.Post("/advance",
              [&](const httplib::Request& q, httplib::Response& r) { reply(r, service.post_advance(q.body)); });
  server.Get("/plan", [&](const httplib::Request&, httplib::Response& r) { reply(r, service.get_plan()); });
  server.Get("/robots", [&](const httplib::Request& q, httplib::Response& r) {
    reply(r, service.get_robots(q.has_param("t") ? std::optional(q.get_param_value("t")) : std::nullopt));
  });
  server.Get("/version", [&](const httplib::Request&, httplib::Response& r) { reply(r, service.get_version()); });
  server.Get("/", [&](const httplib::Request&, httplib::Response& r) { reply(r, service.get_viewer()); });
  server.set_exception_handler([](const httplib::Request&, httplib::Response& r, std::exception_ptr) {
    reply(r, {500, "{\"error\": \"internal error\"}\n"});
  });

  const int port = options.port == 0                                 ? server.bind_to_any_port(options.host)
                   : server.bind_to_port(options.host, options.port) ? options.port
                                                                     : -1;
  if (port < 0) {
    std::cerr << "itplan: cannot listen on " << options.host << ":" << options.port << '\n';
    return kBadInput;
  }
  std::cout << "itplan: serving " << options.scenario << " at http://" << options.host << ":" << port << "/"
            << std::endl;
  if (!signals.signalled()) server.listen_after_bind();
  spdlog::info("stopped");
  return kSolved;
}

}  // namespace itplan::cli
