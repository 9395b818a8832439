#include "ServeCommand.hpp"

#include "BadInput.hpp"
#include "ExitStatus.hpp"
#include "GuardedHttpServer.hpp"
#include "OptionChecks.hpp"
#include "Placing.hpp"

#include <itplan/run/Run.hpp>
#include <itplan/service/PlanningService.hpp>

#include <arpa/inet.h>
#include <netdb.h>
#include <pthread.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <iostream>
#include <memory>
#include <thread>

namespace itplan::cli {
namespace {

constexpr std::size_t kMaxBody = 16u << 20;

void reply(httplib::Response& res, const service::Response& r) {
  res.status = r.status;
  for (const auto& [name, value] : r.headers) res.set_header(name, value);
  res.set_content(r.body, r.content_type.c_str());
}

service::Request request_of(const httplib::Request& q) {
  service::Request r;
  r.method = q.method;
  r.path = q.path;
  for (const auto& [key, value] : q.params) r.params.emplace(key, value);  // the first of each
  for (const auto& [key, value] : q.headers) r.headers.emplace_back(key, value);
  r.body = q.body;
  return r;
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

bool is_loopback(const std::string& host) {
  in_addr v4{};
  if (inet_pton(AF_INET, host.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  return host == "::1" || host == "localhost";
}

// The address as a URL writes it: [v6] in brackets.
std::string url_host(const std::string& host) {
  in6_addr v6{};
  return inet_pton(AF_INET6, host.c_str(), &v6) == 1 ? "[" + host + "]" : host;
}

// Why binding host:port fails, as the system says it (httplib does not).
std::string why_not_bound(const std::string& host, int port) {
  addrinfo hints{}, *found = nullptr;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE;
  const std::string service = std::to_string(port);
  if (const int e = getaddrinfo(host.c_str(), service.c_str(), &hints, &found); e != 0) return gai_strerror(e);
  std::string why = "unknown";
  for (addrinfo* a = found; a; a = a->ai_next) {
    const int sock = socket(a->ai_family, a->ai_socktype, a->ai_protocol);
    if (sock < 0) {
      why = std::strerror(errno);
      continue;
    }
    const int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    const bool bound = bind(sock, a->ai_addr, a->ai_addrlen) == 0;
    why = bound ? "it could be bound a moment later; try again" : std::strerror(errno);
    close(sock);
    if (!bound) break;
  }
  freeaddrinfo(found);
  return why;
}

}  // namespace

void add_serve_command(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<ServeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "serve", "The planning service: an online session behind a JSON HTTP API, with the live viewer at /");
  cmd->add_option("SCENARIO", options->scenario, "Scenario file (YAML, FORMATS version 1)")->required();
  cmd->add_option("--host", options->host,
                  "Address to listen on (another than 127.0.0.1 only when asked: the API has no authentication)")
      ->capture_default_str();
  cmd->add_option("--port", options->port, "Port to listen on; 0: any free one (printed)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed (default: the scenario's seed, else 1)")->check(seed_check());
  cmd->add_flag("--realtime", options->realtime,
                "The clock follows the wall clock (seconds since the service started) instead of POST /advance");
  cmd->add_option("--allow-host", options->allow_host,
                  "A host name requests may address the service by (Host), besides IP addresses and localhost "
                  "(repeatable; names are what DNS rebinding needs, so none is taken unless given)")
      ->allow_extra_args(false);  // one name each time, so a scenario after it stays the scenario
  cmd->add_option("--request-time-limit", options->request_time_limit,
                  "Seconds of planning a POST /tasks may take; tasks it leaves are answered timeout")
      ->check(seconds_check())
      ->capture_default_str();
  cmd->add_option("--read-timeout", options->read_timeout, "Seconds a client has to send a whole request")
      ->check(seconds_check())
      ->capture_default_str();
  cmd->add_option("--late-tolerance", options->late_tolerance,
                  "Seconds a robot reported by POST /robots/NAME/state may be late and count as on time "
                  "(a report is some milliseconds on its way; each late one replans)")
      ->check(seconds_check())
      ->capture_default_str();
  cmd->add_option("--max-tasks", options->max_tasks, "Tasks a POST /tasks may hold (413 beyond)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->callback([options, &run] { run = [options] { return run_serve(*options); }; });
}

int run_serve(const ServeOptions& options) {
  SignalStop signals;  // before any thread starts, so that all inherit the mask
  std::optional<io::LoadedScenario> maybe = load_or_report(options.scenario);
  if (!maybe) return kBadInput;
  ConnectionLimits connection_limits;
  // A day at most: beyond, the milliseconds would not fit.
  connection_limits.read_deadline =
      std::chrono::milliseconds(static_cast<long>(std::min(options.read_timeout, 86400.0) * 1e3));
  connection_limits.max_request_bytes = kMaxBody + (64u << 10);
  GuardedHttpServer server(connection_limits);
  core::CancelToken cancel;
  signals.start([&] {
    cancel.cancel();
    server.shut_down();
  });
  run::RunOptions run_options;
  run_options.seed = options.seed;
  run_options.stop.cancelled_by(cancel);
  int status = kSolved;
  std::optional<run::RunResult> maybe_built = build_or_report(*maybe, run_options, status);
  if (!maybe_built) return status;
  run::RunResult& built = *maybe_built;
  if (!built.planner || built.built != planner::Status::solved) return signals.signalled() ? kSolved : kTimeout;
  service::ServiceLimits limits;
  limits.max_tasks = options.max_tasks;
  limits.request_time_limit = options.request_time_limit;
  limits.late_tolerance = options.late_tolerance;
  limits.busy_wait = options.request_time_limit;
  service::PlanningService service(*built.planner, built.seed, limits, cancel);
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
  // What the policy refuses is answered before the body is read.
  server.set_pre_routing_handler([&](const httplib::Request& q, httplib::Response& r) {
    if (auto refused = service::refusal(service.policy(), request_of(q))) {
      reply(r, *refused);
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  const auto handle = [&](const httplib::Request& q, httplib::Response& r) { reply(r, service.handle(request_of(q))); };
  server.Get(".*", handle);
  server.Post(".*", handle);
  server.Put(".*", handle);
  server.Patch(".*", handle);
  server.Delete(".*", handle);
  server.Options(".*", handle);
  // Answers httplib makes itself (a malformed request line, a URI too long) in JSON too.
  server.set_error_handler([](const httplib::Request&, httplib::Response& r) {
    if (!r.body.empty()) return;
    const std::string why = r.status == 413   ? "the body is larger than " + std::to_string(kMaxBody) + " bytes"
                            : r.status == 414 ? "the URI is too long"
                            : r.status == 404 ? "no such route"
                                              : "a request that is not HTTP/1.1 as the service reads it";
    r.set_content(service::error_response(r.status, "", why).body, "application/json");
  });
  server.set_exception_handler([](const httplib::Request&, httplib::Response& r, std::exception_ptr) {
    reply(r, service::error_response(500, "", "internal error"));
  });

  const int port = options.port == 0                                 ? server.bind_to_any_port(options.host)
                   : server.bind_to_port(options.host, options.port) ? options.port
                                                                     : -1;
  if (port < 0) {
    std::cerr << "itplan: cannot listen on " << url_host(options.host) << ":" << options.port << ": "
              << why_not_bound(options.host, options.port) << '\n';
    return kBadInput;
  }
  server.widen_backlog(256);
  service::RequestPolicy policy;
  policy.port = port;
  policy.allowed_names = options.allow_host;
  policy.max_body = kMaxBody;
  service.set_policy(policy);
  if (!is_loopback(options.host))
    std::cerr << "itplan: warning: listening on " << options.host
              << ", beyond this machine: the API has no authentication, so anyone who can reach the port can add "
                 "tasks and move the clock (docs/formats.md section 9: put a proxy with a token and TLS in front)\n";
  if (const std::string note = service.start_note(); !note.empty()) spdlog::warn("{}", note);
  std::cout << "itplan: serving " << options.scenario << " at http://" << url_host(options.host) << ":" << port << "/"
            << std::endl;
  if (!signals.signalled()) server.listen_after_bind();
  spdlog::info("stopped");
  return kSolved;
}

}  // namespace itplan::cli
