// cpp-httplib's server with the bounds a service on a shared machine needs,
// which httplib's own loop lacks: the time to read a whole request is
// bounded (httplib bounds only the wait between two bytes, so a client
// trickling a header line every few seconds holds a worker for ever), as
// are the bytes a request may send, and a stop ends every read at once.
// One request a connection (Connection: close): the deadline then runs
// from the accept.
#pragma once

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <cstddef>

namespace itplan::cli {

struct ConnectionLimits {
  std::chrono::milliseconds read_deadline{10'000};            // from accept to the request's last byte
  std::size_t max_request_bytes = (16u << 20) + (64u << 10);  // the body's limit and headers
  std::size_t workers = 32;                                   // connections served at once
};

class GuardedHttpServer : public httplib::Server {
 public:
  explicit GuardedHttpServer(ConnectionLimits limits);
  // Ends every read under way and the listening (stop() too); from any thread.
  void shut_down();
  // After binding: room for `connections` waiting to be accepted (httplib
  // listens with a backlog of 5, so a burst of clients waited for SYN
  // retransmissions).
  void widen_backlog(int connections);

 private:
  bool process_and_close_socket(socket_t sock) override;

  ConnectionLimits limits_;
  std::atomic<bool> stopping_{false};
};

}  // namespace itplan::cli
