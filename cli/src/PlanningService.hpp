// The planning service behind `itplan serve` (docs/formats.md section 9):
// an online session answering JSON requests. Transport-free (ServeCommand
// carries it over HTTP), and safe for concurrent callers: one request at a
// time holds the session. A bad request changes nothing.
#pragma once

#include <itplan/planner/Planner.hpp>
#include <itplan/planner/Session.hpp>

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

namespace itplan::cli {

struct ServiceResponse {
  int status = 200;
  std::string body;
  std::string content_type = "application/json";
};

class PlanningService {
 public:
  // Over a built planner, which it borrows.
  PlanningService(planner::Planner& planner, std::uint64_t seed);

  // POST /tasks: one task object or a list, as an arrivals line ("release"
  // defaulting to the clock); the tasks' planned pickup and delivery times.
  ServiceResponse post_tasks(const std::string& body);
  ServiceResponse get_plan();
  // GET /robots?t=T (`t` as given; none: the clock).
  ServiceResponse get_robots(const std::optional<std::string>& t);
  // POST /advance {"now": T}.
  ServiceResponse post_advance(const std::string& body);
  // GET /version: {"version": n, "clock": t}; n grows with every change of the plan.
  ServiceResponse get_version();
  // GET /: the viewer of the plan as it stands, following it live.
  ServiceResponse get_viewer();
  // With --realtime: the clock follows the wall clock (seconds since start).
  void set_clock_source(std::function<double()> now) { wall_ = std::move(now); }

 private:
  // The clock of a request: the session's, or the wall clock's when later.
  void catch_up();
  // The scenario with the session's tasks, and the plan.json of the plan as it stands.
  scenario::Scenario scenario_of_plan() const;
  std::string plan_text() const;

  planner::Planner& planner_;
  std::uint64_t seed_;
  std::mutex lock_;
  planner::Session session_;
  long version_ = 0;
  std::function<double()> wall_;
};

}  // namespace itplan::cli
