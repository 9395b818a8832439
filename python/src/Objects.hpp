// The module's objects (python/src/): Scenario, Plan, Planner and Session
// as C++ values, and the functions of `itplan` that make and use them.
// Module.cpp binds them; itplan/__init__.py is the public face.
#pragma once

#include "Errors.hpp"
#include "Planning.hpp"

#include <itplan/Error.hpp>
#include <itplan/core/Numbers.hpp>
#include <itplan/io/PlanWriter.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/planner/Planner.hpp>
#include <itplan/planner/Session.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace itplan::python {

// A scenario as loaded: the model, its free spaces and where each key is in its text.
struct PyScenario {
  std::shared_ptr<const io::LoadedScenario> loaded;
  std::string file;  // what messages call it
};

struct PyPlan {
  std::shared_ptr<const python::PlannedScenario> planned;
};

// The names of robots or tasks, in order.
template <class Named>
std::vector<std::string> names_of(const std::vector<Named>& items) {
  std::vector<std::string> out;
  for (const auto& item : items) out.push_back(item.name);
  return out;
}

// Plans and scenarios come only from the module's functions: a type setup
// that refuses Python's own `Plan.__new__(Plan)`.
py::custom_type_setup made_by_the_module_only();

PyScenario load(const std::filesystem::path& path);
PyScenario from_yaml(const std::string& text, const std::string& name);
PyScenario place(const PyScenario& s, std::optional<std::uint64_t> seed);
PyPlan plan(const PyScenario& s, std::optional<std::uint64_t> seed, const std::string& method_name,
            std::optional<double> time_limit);
// A session's plan as a Plan: its tasks are the session's.
PyPlan plan_of(const planner::Planner& planner, planner::PlanResult result);
// `itplan import-map` from Python: the scenario text it would write. A source
// it cannot use raises InputError with `file` the source (and `line`,
// `column` in a ROS map YAML); the time limit, TimeoutError; Ctrl-C stops it.
std::string import_map(const std::filesystem::path& source, const std::optional<std::string>& layer,
                       const std::optional<std::array<double, 4>>& bbox, const std::optional<std::string>& crs,
                       double simplify, const std::string& kind, const std::optional<std::string>& kind_field,
                       const std::string& default_terrain,
                       const std::optional<std::map<std::string, std::string>>& classes,
                       const std::optional<std::string>& name, std::optional<double> time_limit, bool keep_origin);
// The method registry (planner/Methods.hpp) as plain Python values.
py::list methods();
void write_svg(const PyPlan& p, const std::filesystem::path& path);
void write_html(const PyPlan& p, const std::filesystem::path& path);
py::array_t<double> trajectory(const PyPlan& p, const std::string& robot, std::optional<double> dt);
// The plan in an export format (run/Export.hpp), as `itplan export` writes it.
void export_plan(const PyPlan& p, const std::filesystem::path& path, const std::optional<std::string>& format,
                 double rate, double max_size_mb);
// Points between the scenario's frames (maps/Georef.hpp), as an (n, 2) array.
py::array_t<double> georef(const PyScenario& s, const std::vector<std::array<double, 2>>& points,
                           const std::string& from, const std::string& to);

// Build once, answer many queries. One query at a time: a second thread that
// calls in while one plans is refused (RuntimeError), never left to race.
class PyPlanner {
 public:
  PyPlanner(const PyScenario& s, std::optional<std::uint64_t> seed) : loaded_(s.loaded) {
    const core::CancelToken cancel;
    auto loaded = loaded_;
    planner_ = run_interruptibly(cancel, [=] {
      core::StopCondition stop;
      stop.cancelled_by(cancel);
      return python::built_planner(*loaded, seed, stop);
    });
  }

  PyPlan plan(std::optional<std::vector<py::dict>> tasks, std::optional<double> time_limit, const std::string& method) {
    const planner::Method m = method_of(method);
    check_time_limit(time_limit);
    planner::PlanRequest request{.method = m};
    if (tasks) {
      for (std::size_t i = 0; i < tasks->size(); ++i) request.tasks.push_back(task_of((*tasks)[i], i, 0.0));
      if (request.tasks.empty()) throw py::value_error("tasks is empty; give None for the scenario's own tasks");
    }
    std::unique_lock<std::mutex> busy(lock_, std::try_to_lock);
    if (!busy.owns_lock()) throw_busy();
    refuse_in_session();
    const core::CancelToken cancel;
    request.stop = time_limit ? core::StopCondition::after(*time_limit) : core::StopCondition();
    request.stop.cancelled_by(cancel);
    auto planner = planner_;
    return PyPlan{std::make_shared<const python::PlannedScenario>(
        run_interruptibly(cancel, [=] { return python::plan_query(*planner, planner::Status::solved, request); }))};
  }

  void forget() {
    std::unique_lock<std::mutex> busy(lock_, std::try_to_lock);
    if (!busy.owns_lock()) throw_busy();
    refuse_in_session();
    planner_->forget();
  }

  // The combined roadmap as GraphML text (the module turns it into networkx).
  std::string roadmap_graphml() {
    std::unique_lock<std::mutex> busy(lock_, std::try_to_lock);
    if (!busy.owns_lock()) throw_busy();
    std::vector<scenario::Task> tasks = planner_->scenario().tasks;
    return io::roadmap_graphml(planner_->scenario(), planner_->roadmap(), tasks, planner_->seed(),
                               planner_->robot_starts());
  }

  // An online session borrows the planner: no other query while it is open.
  std::mutex& lock() { return lock_; }
  planner::Planner& planner() { return *planner_; }
  void open_session() {
    refuse_in_session();
    in_session_ = true;
  }
  void close_session() { in_session_ = false; }
  std::string repr() const {
    const scenario::Scenario& sc = loaded_->scenario;
    return "<itplan.Planner '" + sc.name + "': " + std::to_string(sc.robots.size()) + " robots, " +
           std::to_string(planner_->roadmap().num_vertices()) + " roadmap vertices" +
           (in_session_ ? ", in a session>" : ">");
  }

 private:
  void refuse_in_session() const {
    if (!in_session_) return;
    PyErr_SetString(PyExc_RuntimeError,
                    "an itplan.Session is open on this Planner; close it (session.close()) before planning again");
    throw py::error_already_set();
  }
  [[noreturn]] static void throw_busy() {
    PyErr_SetString(PyExc_RuntimeError,
                    "this Planner is answering a query in another thread; use one Planner per thread");
    throw py::error_already_set();
  }
  std::shared_ptr<const io::LoadedScenario> loaded_;
  std::shared_ptr<planner::Planner> planner_;
  std::mutex lock_;
  bool in_session_ = false;
};

// `self` as a Planner, when its __init__ ran (`Planner.__new__(Planner)`
// makes one whose value was never constructed): TypeError otherwise.
PyPlanner& planner_of(py::handle self);

// An online session over a Planner (planner/Session.hpp): tasks added while
// the fleet works. It holds the Planner, which plans nothing else while the
// session is open; close() (or the end of a `with` block) gives it back.
class PySession {
 public:
  explicit PySession(py::object planner) : owner_(std::move(planner)), planner_(planner_of(owner_)) {
    const auto guard = locked();
    planner_.open_session();
    session_ = std::make_unique<planner::Session>(planner_.planner());
  }
  ~PySession() {
    session_.reset();
    planner_.close_session();
  }
  void close() {
    const auto guard = locked();
    session_.reset();
    planner_.close_session();
  }

  PyPlan add(const std::vector<py::dict>& tasks, double now, std::optional<double> time_limit) {
    check_time_limit(time_limit);
    check_now(now);
    std::vector<scenario::Task> added;
    for (std::size_t i = 0; i < tasks.size(); ++i) added.push_back(task_of(tasks[i], i, now));
    const auto guard = locked();
    planner::Session& session = open();
    const core::CancelToken cancel;
    core::StopCondition stop = time_limit ? core::StopCondition::after(*time_limit) : core::StopCondition();
    stop.cancelled_by(cancel);
    run_interruptibly(cancel, [&] { return session.add(added, now, stop).tasks.size(); });
    return plan_of(planner_.planner(), session.plan());
  }
  void advance(double now) {
    check_now(now);
    const auto guard = locked();
    open().advance(now);
  }
  void finish() {
    const auto guard = locked();
    open().finish();
  }
  PyPlan plan() {
    const auto guard = locked();
    return plan_of(planner_.planner(), open().plan());
  }
  PyPlan history() {
    const auto guard = locked();
    return plan_of(planner_.planner(), open().history());
  }
  double clock() {
    const auto guard = locked();
    return open().clock();
  }

  double late_tolerance() {
    const auto guard = locked();
    return open().late_tolerance();
  }
  void set_late_tolerance(double seconds) {
    if (std::isnan(seconds)) throw py::value_error("late_tolerance: expected a number of seconds, found NaN");
    const auto guard = locked();
    open().set_late_tolerance(seconds);
  }

  // What happens (docs/formats.md section 11): each returns the plan as it
  // stands; ValueError, nothing changed, for what the session refuses.
  PyPlan report(const std::string& robot, double t, const std::vector<double>& pose) {
    if (pose.size() != 3) throw py::value_error("pose must be [x, y, theta]");
    return told([&](planner::Session& s) { s.report(robot_index(robot), t, {pose[0], pose[1], pose[2]}); });
  }
  PyPlan robot_down(const std::string& robot, double t, std::optional<double> until) {
    return told([&](planner::Session& s) { s.robot_down(robot_index(robot), t, until); });
  }
  PyPlan robot_up(const std::string& robot, double t) {
    return told([&](planner::Session& s) { s.robot_up(robot_index(robot), t); });
  }
  PyPlan close_placement(int placement, double from, double until) {
    return told([&](planner::Session& s) { s.close(placement, from, until); });
  }
  // Robots down, by name: until when (None: for good).
  py::dict down() {
    const auto guard = locked();
    py::dict out;
    const auto& down = open().down();
    const auto& robots = planner_.planner().scenario().robots;
    for (std::size_t r = 0; r < down.size(); ++r)
      if (down[r]) out[py::str(robots[r].name)] = std::isinf(*down[r]) ? py::object(py::none()) : py::float_(*down[r]);
    return out;
  }

 private:
  template <class Tell>
  PyPlan told(Tell&& tell) {
    const auto guard = locked();
    planner::Session& session = open();
    try {
      tell(session);
    } catch (const UsageError& e) {
      throw py::value_error(e.what());
    }
    return plan_of(planner_.planner(), session.plan());
  }
  int robot_index(const std::string& name) {
    const int r = planner_.planner().scenario().robot_index(name);
    if (r < 0) throw py::value_error("the scenario has no robot '" + name + "'");
    return r;
  }
  void check_now(double now) {
    if (!(now >= 0 && now <= scenario::ScenarioLimits::max_time))
      throw py::value_error("now must be a number of seconds from 0 to " +
                            core::number_text(scenario::ScenarioLimits::max_time));
    const auto guard = locked();
    if (now < open().clock())
      throw py::value_error("now (" + core::number_text(now) + " s) is before the clock, " +
                            core::number_text(open().clock()) + " s: the clock moves forward only");
  }
  std::unique_lock<std::mutex> locked() {
    std::unique_lock<std::mutex> busy(planner_.lock(), std::try_to_lock);
    if (!busy.owns_lock()) {
      PyErr_SetString(PyExc_RuntimeError, "this Session's Planner is busy in another thread; one call at a time");
      throw py::error_already_set();
    }
    return busy;
  }
  planner::Session& open() {
    if (!session_) {
      PyErr_SetString(PyExc_RuntimeError, "this itplan.Session is closed");
      throw py::error_already_set();
    }
    return *session_;
  }
  py::object owner_;  // keeps the Planner alive
  PyPlanner& planner_;
  std::unique_ptr<planner::Session> session_;
};

}  // namespace itplan::python
