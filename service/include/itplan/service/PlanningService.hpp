// The planning service behind `itplan serve` (docs/formats.md section 9):
// an online session (planner/Session.hpp) answering JSON requests.
// Transport-free: handle() takes a Request and gives its Response; cli
// carries them over HTTP.
//
// Safe for concurrent callers. One state change (POST /tasks, POST
// /advance) at a time holds the session, bounded in tasks and in planning
// time; another waits for it a bounded time, then is told busy (429).
// Reads (GET /plan, /robots, /version, /changes, /) never wait for planning: they
// answer from a snapshot of the plan made once per version. A refused
// request changes nothing.
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/planner/Planner.hpp>
#include <itplan/planner/Session.hpp>
#include <itplan/service/HttpMessage.hpp>
#include <itplan/service/PlanChanges.hpp>
#include <itplan/service/RequestPolicy.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>

namespace itplan::service {

struct ServiceLimits {
  int max_tasks = 64;              // a POST /tasks: more is 413
  double request_time_limit = 10;  // seconds of planning a request; tasks it leaves are `timeout`
  double busy_wait = 10;           // seconds a state change waits for another, at most 3600; 429 after
  int max_depth = 8;               // nesting of a request body (a task list is 3 deep)
  // Seconds a state report may be late and count as on time
  // (Session::set_late_tolerance): what a report spends on its way.
  double late_tolerance = 1.0;
};

class PlanningService {
 public:
  // Over a built planner, which it borrows. `cancel` stops planning under
  // way (SIGTERM); the service answers every later state change 503.
  PlanningService(planner::Planner& planner, std::uint64_t seed, ServiceLimits limits = {},
                  core::CancelToken cancel = {});
  ~PlanningService();

  // The policy (port, allowed names), once listening and before serving.
  void set_policy(RequestPolicy policy) { policy_ = std::move(policy); }
  const RequestPolicy& policy() const { return policy_; }
  // With --realtime: the clock follows the wall clock (seconds since start).
  void set_clock_source(std::function<double()> now) { wall_ = std::move(now); }

  // A whole exchange: the policy first (RequestPolicy.hpp), then the route.
  Response handle(const Request& request);

  // The routes, past the policy.
  // POST /tasks: one task object or a list, as an arrivals line ("release"
  // defaulting to the clock, never before it); each task's status, planned
  // pickup and delivery, and why when it is not solved.
  Response post_tasks(const std::string& body);
  // POST /advance {"now": T}, T from the clock to ScenarioLimits::max_time.
  Response post_advance(const std::string& body);
  // What happens (section 11), each answered as POST /tasks is, for every
  // task of the session: POST /robots/NAME/state {"t", "pose"}, POST
  // /robots/NAME/down {"t", "until"}, POST /robots/NAME/up {"t"}, POST
  // /placements/I/close {"from", "until"}. "t" defaults to the clock.
  // `what` is "state", "down", "up" or "close"; `target` the robot's name
  // or the placement's index, as in the path.
  Response post_fault(const std::string& what, const std::string& target, const std::string& body);
  Response get_plan() const;
  // GET /robots?t=T (`t` as given; none: the clock).
  Response get_robots(const std::optional<std::string>& t) const;
  // GET /version: {"version": n, "clock": t}; n grows with every change of the plan.
  Response get_version() const;
  // GET /changes?since=V: the tasks whose promise (status, pickup,
  // delivery) moved after version V, with what it was at V, and the robots
  // whose trajectories changed; "reload" when V is older than the versions
  // kept (PlanChanges).
  Response get_changes(const std::optional<std::string>& since) const;
  // GET /: the viewer of the plan as it stands, following it live.
  Response get_viewer() const;

  // What a user should know when it starts: the scenario's own tasks are
  // not served (only what is posted is); "" when it has none.
  std::string start_note() const;

 private:
  struct Published;
  struct Snapshot;
  std::shared_ptr<const Snapshot> snapshot() const;
  // Under the session lock: a snapshot of the plan as it stands, published.
  void publish();
  // Under the session lock: the wall clock's time, when later (--realtime).
  void catch_up();
  double clock_now(const Snapshot& s) const;
  std::chrono::milliseconds busy_wait() const;
  // A request body as JSON, or its 400.
  std::variant<nlohmann::json, Response> parsed_body(const std::string& body) const;
  // Each task from `first` on: its status, planned pickup and delivery, and why when not solved.
  nlohmann::json tasks_answer(int first) const;
  // The tasks before `first` whose promise the latest version moved, each
  // with what it was (a POST's "moved").
  nlohmann::json moved_answer(int first) const;
  // Takes the session for a state change (waiting at most busy_wait()) and
  // catches the clock up; or the answer why not (429, 503).
  std::optional<Response> hold_session(std::unique_lock<std::timed_mutex>& guard);

  planner::Planner& planner_;
  std::uint64_t seed_;
  ServiceLimits limits_;
  core::CancelToken cancel_;
  RequestPolicy policy_;
  std::function<double()> wall_;
  std::timed_mutex session_lock_;
  planner::Session session_;
  long version_ = 0;
  std::uint64_t published_revision_ = 0;  // the session's revision() last published
  mutable std::mutex snapshot_lock_;
  std::shared_ptr<const Snapshot> snapshot_;
  mutable std::mutex changes_lock_;
  PlanChanges changes_;
};

}  // namespace itplan::service
