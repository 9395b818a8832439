#include <itplan/service/RequestPolicy.hpp>

#include <nlohmann/json.hpp>

#include <arpa/inet.h>
#include <algorithm>
#include <cctype>
#include <charconv>

namespace itplan::service {
namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

bool is_ipv4(const std::string& text) {
  in_addr address{};
  return inet_pton(AF_INET, text.c_str(), &address) == 1;
}

bool is_ipv6(const std::string& text) {
  in6_addr address{};
  return inet_pton(AF_INET6, text.c_str(), &address) == 1;
}

// The media type of a Content-Type value, without parameters, in lower case.
std::string media_type(const std::string& value) { return lower(trimmed(value.substr(0, value.find(';')))); }

}  // namespace

Response error_response(int status, const std::string& field, const std::string& message) {
  const nlohmann::json body{{"error", field.empty() ? message : field + ": " + message}, {"field", field}};
  return {status, body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n"};
}

bool names_this_service(const RequestPolicy& policy, const std::string& host) {
  std::string name = lower(host);
  int port = 80;
  // "[v6]:port", "[v6]", "name:port", "name".
  const auto close = name.rfind(']');
  const auto colon = name.rfind(':');
  if (colon != std::string::npos && (close == std::string::npos || colon > close)) {
    const std::string digits = name.substr(colon + 1);
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), port);
    if (digits.empty() || error != std::errc() || end != digits.data() + digits.size()) return false;
    name.resize(colon);
  }
  if (port != policy.port) return false;
  if (name.size() > 2 && name.front() == '[' && name.back() == ']') return is_ipv6(name.substr(1, name.size() - 2));
  // A name is what DNS rebinding needs; an address is not.
  if (is_ipv4(name) || name == "localhost") return true;
  return std::any_of(policy.allowed_names.begin(), policy.allowed_names.end(),
                     [&](const std::string& allowed) { return lower(allowed) == name; });
}

std::optional<Response> refusal(const RequestPolicy& policy, const Request& request) {
  if (!request.has_header("Host")) return error_response(400, "Host", "missing; HTTP/1.1 requests name their host");
  const std::string host = request.header("Host");
  if (!names_this_service(policy, host))
    return error_response(403, "Host",
                          "expected this service's address (an IP address or localhost, port " +
                              std::to_string(policy.port) + ", or a name given by --allow-host), found '" + host + "'");
  // Bodies of unknown length are not read: Content-Length bounds them before a byte is.
  if (request.has_header("Transfer-Encoding"))
    return error_response(
        411, "Transfer-Encoding",
        "not taken; send the body with a Content-Length (at most " + std::to_string(policy.max_body) + " bytes)");
  if (request.has_header("Content-Length")) {
    const std::string text = trimmed(request.header("Content-Length"));
    std::size_t length = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), length);
    if (text.empty() || error != std::errc() || end != text.data() + text.size())
      return error_response(400, "Content-Length", "expected a number of bytes, found '" + text + "'");
    if (length > policy.max_body)
      return error_response(413, "Content-Length",
                            "expected a body of at most " + std::to_string(policy.max_body) + " bytes, found " + text);
  }
  if (request.method != "POST") return std::nullopt;
  // A state change: from no page (curl, Python) or from the service's own page.
  if (request.has_header("Origin")) {
    const std::string origin = lower(trimmed(request.header("Origin")));
    if (origin != "http://" + lower(host))
      return error_response(403, "Origin",
                            "a state change is taken only from this service's own page (http://" + host +
                                ") or from outside a browser, found '" + request.header("Origin") + "'");
  }
  if (request.has_header("Sec-Fetch-Site")) {
    const std::string site = lower(trimmed(request.header("Sec-Fetch-Site")));
    if (site != "same-origin" && site != "none")
      return error_response(403, "Sec-Fetch-Site",
                            "a state change is taken only from this service's own page, found '" + site + "'");
  }
  if (media_type(request.header("Content-Type")) != "application/json")
    return error_response(415, "Content-Type",
                          "expected application/json, found '" + request.header("Content-Type") + "'");
  return std::nullopt;
}

}  // namespace itplan::service
