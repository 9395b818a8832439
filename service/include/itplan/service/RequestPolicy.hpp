// Which requests the planning service takes before it reads their bodies
// (docs/formats.md section 9, "What the service protects"): a browser page
// of another site must neither change the plan nor, through DNS rebinding,
// read it. Host must name the service itself (an IP address, localhost, or
// a name the operator allowed); a state change must come from no browser
// page or from the service's own (Origin, Sec-Fetch-Site), and carry JSON
// (a form or text/plain body is what a page can send without asking).
#pragma once

#include <itplan/service/HttpMessage.hpp>

#include <optional>
#include <string>
#include <vector>

namespace itplan::service {

struct RequestPolicy {
  int port = 0;                                 // the one the service listens on
  std::vector<std::string> allowed_names = {};  // host names besides IP addresses and localhost
  std::size_t max_body = 16u << 20;             // bytes; 413 beyond
};

// Why the request is refused (its answer: 400, 403, 405, 411, 413 or 415),
// or nothing when it may go on. Looks at the method, path and headers only.
std::optional<Response> refusal(const RequestPolicy& policy, const Request& request);

// Whether `host` (a Host header's value) names this service: an IPv4 or
// bracketed IPv6 address, localhost, or an allowed name, with the port or
// none (then the default port, 80, which must be the port).
bool names_this_service(const RequestPolicy& policy, const std::string& host);

// An error answer: {"error": "FIELD: MESSAGE", "field": FIELD}.
Response error_response(int status, const std::string& field, const std::string& message);

}  // namespace itplan::service
