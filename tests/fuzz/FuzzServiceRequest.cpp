// libFuzzer target over a request to the planning service as it reaches the
// service (service/PlanningService.hpp): the method, path, headers and body
// that the transport took from the bytes. Any input must be answered with a
// status the service documents and a JSON body that says why (or the plan,
// or the viewer); a crash, a hang or an undocumented status is a finding.
//
// Input: "METHOD PATH\n" then "Name: value" lines, an empty line, the body.
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/service/PlanningService.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>

namespace {

const char* const kScenario = R"(version: 1
name: yard
world:
  bounds: [0, 0, 100, 60]
  default_terrain: land
  obstacles: [{polygon: [[30, 10], [34, 10], [34, 20], [30, 20]]}]
agent_types:
  cart: {terrain: [land], footprint: {box: [2.0, 1.0]}, speed: 1.5}
robots:
  - {name: a, type: cart, start: [10, 30, 0]}
  - {name: b, type: cart, start: [90, 30, 3.14159]}
tasks: []
planner: {samples: 150, k: 8}
)";

itplan::service::Request request_of(const std::string& text) {
  itplan::service::Request r;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const auto space = line.find(' ');
  r.method = line.substr(0, space);
  std::string target = space == std::string::npos ? "/" : line.substr(space + 1);
  if (const auto q = target.find('?'); q != std::string::npos) {
    const std::string query = target.substr(q + 1);
    if (const auto eq = query.find('='); eq != std::string::npos) r.params[query.substr(0, eq)] = query.substr(eq + 1);
    target.resize(q);
  }
  r.path = target;
  bool host = false;
  while (std::getline(in, line) && !line.empty()) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string name = line.substr(0, colon), value = line.substr(colon + 1 + (colon + 1 < line.size()));
    host = host || name == "Host";
    r.headers.emplace_back(name, value);
  }
  if (!host) r.headers.emplace_back("Host", "127.0.0.1:8080");  // most inputs reach the routes
  std::ostringstream body;
  body << in.rdbuf();
  r.body = body.str();
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const itplan::io::LoadedScenario loaded = itplan::io::load_scenario_text(kScenario, "yard.yaml");
  static itplan::planner::Planner* const planner = [] {
    auto* p = new itplan::planner::Planner(loaded.scenario, loaded.free_spaces, 1);  // for the process
    p->build();
    return p;
  }();
  // A service of its own for each input, so that inputs do not add up.
  itplan::service::ServiceLimits limits;
  limits.request_time_limit = 0.2;
  limits.max_tasks = 4;
  itplan::service::PlanningService service(*planner, 1, limits);
  service.set_policy({.port = 8080});
  const std::string text(reinterpret_cast<const char*>(data), size);
  const itplan::service::Response r = service.handle(request_of(text));
  static const std::set<int> documented{200, 400, 403, 404, 405, 411, 413, 415, 429, 503};
  if (!documented.count(r.status)) std::abort();
  if (r.content_type == "application/json") {
    const nlohmann::json body = nlohmann::json::parse(r.body, nullptr, false);
    if (body.is_discarded()) std::abort();
    if (r.status != 200 && (!body.is_object() || !body.contains("error"))) std::abort();
  }
  return 0;
}
