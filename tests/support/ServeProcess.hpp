// `itplan serve` started by a test on a free port of 127.0.0.1, spoken to
// with curl, and stopped by SIGTERM, all bounded in time.
#pragma once

#include "support/Command.hpp"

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
#include <string>
#include <thread>
#include <vector>

namespace itplan::test {

// The service on a free port (of 127.0.0.1 unless `extra` says --host);
// stopped (SIGTERM) when it goes. What it prints on stderr is kept.
class Service {
 public:
  explicit Service(const std::string& scenario, const std::vector<std::string>& extra = {}) {
    static int made = 0;
    err_path_ = temp_path("serve-" + std::to_string(getpid()) + "-" + std::to_string(++made) + ".err").string();
    int out[2];
    if (pipe(out) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);  // never outlives a test that crashed
      if (!std::freopen(err_path_.c_str(), "w", stderr)) _exit(127);
      dup2(out[1], STDOUT_FILENO);
      close(out[0]);
      std::vector<std::string> args{itplan_exe(), "serve", scenario, "--port", "0", "-q"};
      args.insert(args.end(), extra.begin(), extra.end());
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    close(out[1]);
    // The line saying where it listens, within two minutes (it builds first).
    std::string text;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
    std::smatch m;
    static const std::regex where("http://([0-9.]+|\\[[0-9a-f:]+\\]):([0-9]+)/");
    while (!std::regex_search(text, m, where) && std::chrono::steady_clock::now() < deadline) {
      pollfd p{out[0], POLLIN, 0};
      if (poll(&p, 1, 1000) <= 0) continue;
      char buffer[256];
      const ssize_t n = read(out[0], buffer, sizeof buffer);
      if (n <= 0) break;
      text.append(buffer, static_cast<std::size_t>(n));
    }
    close(out[0]);
    if (std::regex_search(text, m, where)) host_ = m[1], port_ = std::stoi(m[2]);
  }
  ~Service() { stop(); }
  // SIGTERM, then its exit status within ten seconds (-1: it had to be killed).
  int stop() {
    if (pid_ <= 0) return status_;
    kill(pid_, SIGTERM);
    for (int i = 0; i < 200; ++i) {
      int raw = 0;
      if (waitpid(pid_, &raw, WNOHANG) == pid_) {
        pid_ = 0;
        return status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = 0;
    return status_ = -1;
  }
  int port() const { return port_; }
  pid_t pid() const { return pid_; }
  // As it printed it: "127.0.0.1", "[::1]".
  const std::string& host() const { return host_; }
  std::string url(const std::string& path) const { return "http://127.0.0.1:" + std::to_string(port_) + path; }
  std::string err() const { return slurp(err_path_); }

 private:
  std::string err_path_;
  std::string host_;
  pid_t pid_ = -1;
  int port_ = -1;
  int status_ = -1;
};

struct Reply {
  int status = 0;
  std::string body;
};

// An HTTP status as curl writes it; -1 for anything else.
inline int status_of(const std::string& text) {
  return text.size() == 3 && std::all_of(text.begin(), text.end(), ::isdigit) ? std::stoi(text) : -1;
}

// curl's answer: the body and the HTTP status.
inline Reply curl(const std::string& args) {
  const CommandRun r = run_command("curl -s -S --max-time 60 -w '\\n%{http_code}' " + args);
  const auto cut = r.out.rfind('\n');
  if (r.status != 0 || cut == std::string::npos) return {-1, r.out + r.err};
  return {status_of(r.out.substr(cut + 1)), r.out.substr(0, cut)};
}

inline Reply post(const Service& s, const std::string& path, const std::string& body) {
  return curl("-X POST -H 'Content-Type: application/json' --data-binary @" + write_temp("body.json", body) + " " +
              s.url(path));
}

}  // namespace itplan::test
