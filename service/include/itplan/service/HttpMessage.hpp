// A request to the planning service and its answer, as plain data: the
// service (PlanningService.hpp) is tested without a socket, and any
// transport (cli's HTTP server, a test, an embedding program) carries them.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace itplan::service {

struct Request {
  std::string method;                                        // "GET", "POST", ...
  std::string path;                                          // without the query: "/robots"
  std::map<std::string, std::string> params;                 // the query's: t=12.5
  std::vector<std::pair<std::string, std::string>> headers;  // as sent
  std::string body;

  // The first header of that name, compared without case; "" when none.
  std::string header(std::string_view name) const;
  bool has_header(std::string_view name) const;
};

struct Response {
  Response() = default;
  Response(int code, std::string text, std::string type = "application/json")
      : status(code), body(std::move(text)), content_type(std::move(type)) {}
  int status = 200;
  std::string body;
  std::string content_type = "application/json";
  std::vector<std::pair<std::string, std::string>> headers = {};  // besides Content-Type
};

}  // namespace itplan::service
