#include "GuardedHttpServer.hpp"

#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>

namespace itplan::cli {
namespace {

using Clock = std::chrono::steady_clock;

// Waits in slices, so that a stop is seen within one.
constexpr std::chrono::milliseconds kSlice{100};
constexpr std::chrono::seconds kWriteTimeout{5};

void address_of(socket_t sock, bool peer, std::string& ip, int& port) {
  sockaddr_storage address{};
  socklen_t length = sizeof address;
  const int got = peer ? getpeername(sock, reinterpret_cast<sockaddr*>(&address), &length)
                       : getsockname(sock, reinterpret_cast<sockaddr*>(&address), &length);
  if (got != 0) return;
  char host[NI_MAXHOST], service[NI_MAXSERV];
  if (getnameinfo(reinterpret_cast<sockaddr*>(&address), length, host, sizeof host, service, sizeof service,
                  NI_NUMERICHOST | NI_NUMERICSERV) == 0) {
    ip = host;
    port = std::atoi(service);
  }
}

// A socket read against one deadline for the whole request, and a budget of bytes.
class DeadlineStream : public httplib::Stream {
 public:
  DeadlineStream(socket_t sock, Clock::time_point deadline, std::size_t budget, const std::atomic<bool>& stopping)
      : sock_(sock), deadline_(deadline), budget_(budget), stopping_(stopping) {}

  bool is_readable() const override { return wait(POLLIN, deadline_); }
  bool is_writable() const override { return wait(POLLOUT, Clock::now() + kWriteTimeout); }

  ssize_t read(char* ptr, size_t size) override {
    if (budget_ == 0 || !is_readable()) return -1;
    const ssize_t n = recv(sock_, ptr, std::min(size, budget_), 0);
    if (n > 0) budget_ -= static_cast<std::size_t>(n);
    return n;
  }
  ssize_t write(const char* ptr, size_t size) override {
    std::size_t sent = 0;
    while (sent < size) {
      if (!is_writable()) return -1;
      const ssize_t n = send(sock_, ptr + sent, size - sent, MSG_NOSIGNAL);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return -1;
      sent += static_cast<std::size_t>(n);
    }
    return static_cast<ssize_t>(size);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override { address_of(sock_, true, ip, port); }
  void get_local_ip_and_port(std::string& ip, int& port) const override { address_of(sock_, false, ip, port); }
  socket_t socket() const override { return sock_; }

 private:
  bool wait(short events, Clock::time_point until) const {
    while (!stopping_) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
      if (left.count() <= 0) return false;
      pollfd p{sock_, events, 0};
      const int ready = poll(&p, 1, static_cast<int>(std::min(left, kSlice).count()));
      if (ready > 0) return (p.revents & (events | POLLHUP | POLLERR)) != 0;
      if (ready < 0 && errno != EINTR) return false;
    }
    return false;
  }

  socket_t sock_;
  Clock::time_point deadline_;
  std::size_t budget_;
  const std::atomic<bool>& stopping_;
};

}  // namespace

GuardedHttpServer::GuardedHttpServer(ConnectionLimits limits) : limits_(limits) {
  const std::size_t workers = limits_.workers;
  new_task_queue = [workers] { return new httplib::ThreadPool(workers); };
}

void GuardedHttpServer::shut_down() {
  stopping_ = true;
  stop();
}

void GuardedHttpServer::widen_backlog(int connections) { ::listen(svr_sock_, connections); }

bool GuardedHttpServer::process_and_close_socket(socket_t sock) {
  // An answer is written in pieces (headers, body): without this, Nagle's
  // algorithm holds the body for the client's delayed acknowledgement.
  const int yes = 1;
  setsockopt(sock, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
  DeadlineStream stream(sock, Clock::now() + limits_.read_deadline, limits_.max_request_bytes, stopping_);
  bool closed = false;
  const bool served = !stopping_ && process_request(stream, /*close_connection=*/true, closed, nullptr);
  // The answer first, then what the client may still be sending (a body
  // refused unread) is drained briefly, so that closing does not reset the
  // connection before the client has read the answer.
  shutdown(sock, SHUT_WR);
  char sink[4096];
  const auto until = Clock::now() + std::chrono::milliseconds(200);
  std::size_t drained = 0;
  for (int wait_ms = 0; Clock::now() < until && drained < (1u << 20); wait_ms = 50) {
    pollfd p{sock, POLLIN, 0};
    if (poll(&p, 1, wait_ms) <= 0) break;  // nothing pending: close at once
    const ssize_t n = recv(sock, sink, sizeof sink, 0);
    if (n <= 0) break;
    drained += static_cast<std::size_t>(n);
  }
  close(sock);
  return served;
}

}  // namespace itplan::cli
