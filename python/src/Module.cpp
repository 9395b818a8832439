// The `itplan` Python module's compiled part (`itplan._itplan`): scenarios,
// plans and the library's errors; itplan/__init__.py is the public face.
#include "Planning.hpp"
#include "Views.hpp"

#include <itplan/core/Numbers.hpp>
#include <itplan/io/Diagnostic.hpp>
#include <itplan/io/PlanWriter.hpp>
#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/io/ScenarioWriter.hpp>
#include <itplan/maps/Georef.hpp>
#include <itplan/maps/MapImport.hpp>
#include <itplan/placement/AutoPlacement.hpp>
#include <itplan/planner/Methods.hpp>
#include <itplan/planner/Session.hpp>
#include <itplan/render/Picture.hpp>
#include <itplan/run/BenchRow.hpp>
#include <itplan/run/Export.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>

namespace py = pybind11;
using namespace itplan;

namespace {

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

PyObject* g_input_error = nullptr;         // itplan.InputError, set by __init__.py
PyObject* g_missing_file_error = nullptr;  // itplan.MissingFileError (FileNotFoundError and InputError)

// Plans and scenarios come only from the module's functions. Python's own
// `Plan.__new__(Plan)` would make an instance whose C++ value pybind11
// allocates lazily and never constructs: refused instead.
PyObject* refuse_new(PyTypeObject* type, PyObject*, PyObject*) {
  const char* name = std::strrchr(type->tp_name, '.');  // "itplan._itplan.Plan"
  PyErr_Format(PyExc_TypeError, "itplan.%s objects cannot be made directly; they come from itplan's functions",
               name ? name + 1 : type->tp_name);
  return nullptr;
}

py::custom_type_setup made_by_the_module_only() {
  return py::custom_type_setup([](PyHeapTypeObject* heap) { heap->ht_type.tp_new = &refuse_new; });
}

// Raises itplan.InputError with the first problem's place and every problem in its text.
[[noreturn]] void raise_input_error(const io::InputError& e) {
  const auto& all = e.diagnostics();
  const io::Diagnostic* first = nullptr;
  for (const auto& d : all)
    if (d.severity == scenario::Severity::error) {
      first = &d;
      break;
    }
  if (!first && !all.empty()) first = &all.front();
  std::string text;
  for (const auto& d : all) text += (text.empty() ? "" : "\n") + d.str();
  // A file that is not there is also FileNotFoundError, as open() would say.
  const bool missing = first && first->message == io::kNoSuchFile && g_missing_file_error;
  py::object cls = py::reinterpret_borrow<py::object>(missing         ? g_missing_file_error
                                                      : g_input_error ? g_input_error
                                                                      : PyExc_ValueError);
  py::object error = missing ? cls(ENOENT, "No such file or directory", first->file) : cls(text);
  error.attr("file") = first ? py::cast(first->file) : py::none();
  error.attr("line") = first ? py::cast(first->line) : py::none();
  error.attr("column") = first ? py::cast(first->column) : py::none();
  error.attr("path") = first ? py::cast(first->path) : py::none();
  error.attr("message") = first ? py::cast(first->message) : py::none();
  error.attr("diagnostics") = py::cast([&] {
    std::vector<std::string> out;
    for (const auto& d : all) out.push_back(d.str());
    return out;
  }());
  PyErr_SetObject(cls.ptr(), error.ptr());
  throw py::error_already_set();
}

template <class F>
auto input_errors_as_python(F&& f) {
  try {
    return f();
  } catch (const io::InputError& e) {
    raise_input_error(e);
  }
}

PyScenario load(const std::filesystem::path& path) {
  return input_errors_as_python([&] {
    py::gil_scoped_release unlocked;
    return PyScenario{std::make_shared<const io::LoadedScenario>(io::load_scenario_file(path.string())), path.string()};
  });
}

PyScenario from_yaml(const std::string& text, const std::string& name) {
  return input_errors_as_python([&] {
    py::gil_scoped_release unlocked;
    return PyScenario{std::make_shared<const io::LoadedScenario>(io::load_scenario_text(text, name)), name};
  });
}

// Runs `work` on a thread of its own while this one, the GIL released, looks
// for Ctrl-C ten times a second: a KeyboardInterrupt cancels the work (through
// `cancel`) within a second. The library's errors become Python's.
template <class Work>
auto run_interruptibly(const core::CancelToken& cancel, Work work) -> decltype(work()) {
  auto running = std::async(std::launch::async, std::move(work));
  {
    py::gil_scoped_release unlocked;
    while (running.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready) {
      py::gil_scoped_acquire locked;
      if (PyErr_CheckSignals() != 0) {
        cancel.cancel();
        {
          py::gil_scoped_release again;
          running.wait();
        }
        throw py::error_already_set();
      }
    }
  }
  try {
    return running.get();
  } catch (const io::InputError& e) {
    raise_input_error(e);
  } catch (const core::Stopped& e) {
    if (e.reason == core::StopReason::time_limit) {
      PyErr_SetString(PyExc_TimeoutError, "the time limit ran out while placing templates or building");
      throw py::error_already_set();
    }
    throw;
  } catch (const placement::PlacementError& e) {
    throw py::value_error(e.what());
  } catch (const scenario::InvalidScenario& e) {
    throw py::value_error(e.what());
  }
}

planner::Method method_of(const std::string& name) {
  if (const planner::MethodInfo* m = planner::find_method(name)) return m->method;
  std::string names;
  for (const planner::MethodInfo& m : planner::registered_methods()) {
    names += (names.empty() ? "'" : ", '") + m.name + "'";
    for (const std::string& alias : m.aliases) names += " (also '" + alias + "')";
  }
  throw py::value_error("method must be one of " + names + ", not '" + name + "'");
}

// The method registry (planner/Methods.hpp) as plain Python values.
py::list methods() {
  py::list out;
  const scenario::PlannerSettings defaults;
  for (const planner::MethodInfo& m : planner::registered_methods()) {
    py::list params;
    for (const planner::MethodParam& p : m.params) {
      py::dict param;
      param["name"] = p.name;
      param["kind"] = p.kind;
      param["range"] = p.range;
      param["default"] = p.get(defaults);
      param["description"] = p.description;
      params.append(param);
    }
    py::dict method;
    method["name"] = m.name;
    method["aliases"] = m.aliases;
    method["summary"] = m.summary;
    method["params"] = params;
    out.append(method);
  }
  return out;
}

void check_time_limit(const std::optional<double>& time_limit) {
  if (time_limit && !(*time_limit > 0 && std::isfinite(*time_limit)))
    throw py::value_error("time_limit must be a number of seconds above 0");
}

PyPlan plan(const PyScenario& s, std::optional<std::uint64_t> seed, const std::string& method_name,
            std::optional<double> time_limit) {
  const planner::Method method = method_of(method_name);
  check_time_limit(time_limit);
  const core::CancelToken cancel;
  auto loaded = s.loaded;
  return PyPlan{std::make_shared<const python::PlannedScenario>(
      run_interruptibly(cancel, [=] { return python::plan_loaded(*loaded, seed, method, time_limit, cancel); }))};
}

// `itplan import-map` from Python: the scenario text it would write. A source
// it cannot use raises InputError with `file` the source (and `line`,
// `column` in a ROS map YAML); the time limit, TimeoutError; Ctrl-C stops it.
std::string import_map(const std::filesystem::path& source, const std::optional<std::string>& layer,
                       const std::optional<std::array<double, 4>>& bbox, const std::optional<std::string>& crs,
                       double simplify, const std::string& kind, const std::optional<std::string>& kind_field,
                       const std::string& default_terrain,
                       const std::optional<std::map<std::string, std::string>>& classes,
                       const std::optional<std::string>& name, std::optional<double> time_limit, bool keep_origin) {
  check_time_limit(time_limit);
  maps::MapImportOptions o;
  o.keep_origin = keep_origin;
  o.source = source.string();
  o.layer = layer.value_or("");
  o.bbox = bbox;
  o.crs = crs.value_or("");
  o.simplify = simplify;
  o.kind = kind;
  o.kind_field = kind_field.value_or("");
  o.default_terrain = default_terrain;
  if (classes)
    for (const auto& [value, k] : *classes) o.classes.emplace_back(value, k);
  o.name = name.value_or("");
  if (!(simplify >= 0.0) || !std::isfinite(simplify)) throw py::value_error("simplify must be 0 or more metres");
  if (bbox && (!((*bbox)[0] < (*bbox)[2]) || !((*bbox)[1] < (*bbox)[3])))
    throw py::value_error("bbox: expected (xmin, ymin, xmax, ymax) with xmin < xmax and ymin < ymax");
  const core::CancelToken cancel;
  o.stop = time_limit ? core::StopCondition::after(*time_limit) : core::StopCondition();
  o.stop.cancelled_by(cancel);
  try {
    return run_interruptibly(cancel, [o] { return maps::imported_map_yaml(maps::import_map(o), o.source); });
  } catch (const maps::MapImportStopped& e) {
    PyErr_SetString(PyExc_TimeoutError, (o.source + ": " + e.what()).c_str());
    throw py::error_already_set();
  } catch (const maps::MapImportError& e) {
    py::object cls = py::reinterpret_borrow<py::object>(g_input_error ? g_input_error : PyExc_ValueError);
    py::object error = cls(std::string(e.what()));
    error.attr("file") = py::cast(o.source);
    error.attr("line") = e.line() > 0 ? py::cast(e.line()) : py::none();
    error.attr("column") = e.column() > 0 ? py::cast(e.column()) : py::none();
    error.attr("message") = py::cast(e.message());
    error.attr("diagnostics") = py::cast(std::vector<std::string>{e.what()});
    PyErr_SetObject(cls.ptr(), error.ptr());
    throw py::error_already_set();
  }
}

// A scenario with its automatic placements resolved, loaded back from the
// YAML `itplan place` would write (so that it has positions for messages).
PyScenario place(const PyScenario& s, std::optional<std::uint64_t> seed) {
  const core::CancelToken cancel;
  auto loaded = s.loaded;
  const std::uint64_t used = run::seed_for(loaded->scenario, seed);
  const std::string name = s.file + " (placed)";
  return run_interruptibly(cancel, [=] {
    core::StopCondition stop;
    stop.cancelled_by(cancel);
    const scenario::Scenario resolved = python::resolve_placements(*loaded, used, stop);
    return PyScenario{
        std::make_shared<const io::LoadedScenario>(io::load_scenario_text(io::scenario_yaml(resolved), name)), name};
  });
}

// tasks[i] of a Python list: {'name', 'start', 'goal'} and optionally
// 'radius' and 'release' (else `release`).
scenario::Task task_of(const py::dict& t, std::size_t i, double release) {
  const auto bad = [&] {
    return py::value_error(
        "tasks[" + std::to_string(i) +
        "]: expected {'name': str, 'start': [x, y], 'goal': [x, y], 'radius': float, 'release': float}");
  };
  scenario::Task task;
  task.release = release;
  for (const auto& [key, value] : t) {
    const std::string name = py::str(key);
    if (name != "name" && name != "start" && name != "goal" && name != "radius" && name != "release")
      throw py::value_error("tasks[" + std::to_string(i) + "]: unknown key '" + name +
                            "'; expected name, start, goal, radius, release");
  }
  try {
    if (!t.contains("name") || !t.contains("start") || !t.contains("goal")) throw bad();
    task.name = py::cast<std::string>(t["name"]);
    const auto start = py::cast<std::vector<double>>(t["start"]);
    const auto goal = py::cast<std::vector<double>>(t["goal"]);
    if (start.size() != 2 || goal.size() != 2) throw bad();
    task.start = {start[0], start[1]};
    task.goal = {goal[0], goal[1]};
    if (t.contains("radius")) task.radius = py::cast<double>(t["radius"]);
    if (t.contains("release")) task.release = py::cast<double>(t["release"]);
  } catch (const py::cast_error&) {
    throw bad();
  }
  return task;
}

// A session's plan as a Plan: its tasks are the session's.
PyPlan plan_of(const planner::Planner& planner, planner::PlanResult result) {
  auto out = std::make_shared<python::PlannedScenario>();
  out->scenario = planner.scenario();
  out->scenario.tasks = result.queried;
  out->seed = planner.seed();
  out->json = io::plan_json(out->scenario, result, out->seed);
  out->result = std::move(result);
  return PyPlan{std::move(out)};
}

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
PyPlanner& planner_of(py::handle self) {
  auto* instance = reinterpret_cast<py::detail::instance*>(self.ptr());
  if (!instance->get_value_and_holder(py::detail::get_type_info(typeid(PyPlanner))).holder_constructed()) {
    PyErr_SetString(PyExc_TypeError,
                    "this itplan.Planner was never initialised; make one with itplan.Planner(scenario)");
    throw py::error_already_set();
  }
  return py::cast<PyPlanner&>(self);
}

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

 private:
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

void write_svg(const PyPlan& p, const std::filesystem::path& path) {
  const auto& planned = *p.planned;
  io::write_file_atomically(path,
                            render::map_svg(planned.scenario, render::drawing_of(planned.scenario, planned.result)));
}

void write_html(const PyPlan& p, const std::filesystem::path& path) {
  const auto& planned = *p.planned;
  io::write_file_atomically(
      path, render::plan_html(planned.scenario, render::drawing_of(planned.scenario, planned.result), planned.json,
                              "plan.json"));
}

py::array_t<double> trajectory(const PyPlan& p, const std::string& robot, std::optional<double> dt) {
  const auto& robots = p.planned->scenario.robots;
  const auto& schedule = p.planned->result.schedule;
  for (std::size_t i = 0; i < robots.size(); ++i)
    if (robots[i].name == robot) {
      if (i >= schedule.robots.size())
        throw py::key_error("robot '" + robot + "' has no trajectory: the plan has no schedule");
      return python::trajectory_array(schedule.robots[i], dt, python::horizon_of(schedule));
    }
  throw py::key_error("no robot '" + robot + "' in the scenario");
}

// The plan in an export format (run/Export.hpp), as `itplan export` writes it.
void export_plan(const PyPlan& p, const std::filesystem::path& path, const std::optional<std::string>& format,
                 double rate, double max_size_mb) {
  const run::ExportFormat chosen = run::export_format(path.string(), format);
  if (!chosen.format) throw py::value_error(chosen.problem);
  if (!(rate > 0) || !std::isfinite(rate)) throw py::value_error("rate must be a positive number of samples a second");
  if (!(max_size_mb > 0) || !std::isfinite(max_size_mb)) throw py::value_error("max_size_mb must be a positive number");
  try {
    run::write_export(p.planned->scenario, p.planned->json, "plan.json", path.string(), *chosen.format, rate,
                      max_size_mb * 1e6);
  } catch (const maps::GeorefError& e) {
    throw py::value_error(e.what());
  }
}

// Points between the scenario's frames (maps/Georef.hpp), as an (n, 2) array.
py::array_t<double> georef(const PyScenario& s, const std::vector<std::array<double, 2>>& points,
                           const std::string& from, const std::string& to) {
  const auto a = maps::frame_from_string(from), b = maps::frame_from_string(to);
  if (!a || !b) throw py::value_error("frames are 'wgs84', 'map' and 'local', not '" + (a ? to : from) + "'");
  std::vector<geometry::Point2> in;
  for (const auto& p : points) in.emplace_back(p[0], p[1]);
  std::vector<geometry::Point2> converted;
  try {
    converted = maps::convert_points(s.loaded->scenario.world.georef, *a, *b, in);
  } catch (const maps::GeorefError& e) {
    throw py::value_error(e.what());
  }
  py::array_t<double> out({static_cast<py::ssize_t>(converted.size()), static_cast<py::ssize_t>(2)});
  auto o = out.mutable_unchecked<2>();
  for (std::size_t k = 0; k < converted.size(); ++k) o(k, 0) = converted[k].x(), o(k, 1) = converted[k].y();
  return out;
}

}  // namespace

PYBIND11_MODULE(_itplan, m) {
  m.doc() = "The compiled part of itplan; use the itplan package.";
  // A file that cannot be written is the operating system's kind of error.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const itplan::OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  m.attr("__version__") = ITPLAN_VERSION;  // the project's, from CMake
  m.def("_set_input_error", [](py::object cls, py::object missing) {
    Py_XINCREF(cls.ptr());
    g_input_error = cls.ptr();
    Py_XINCREF(missing.ptr());
    g_missing_file_error = missing.ptr();
  });

  py::class_<PyScenario>(m, "Scenario", "A scenario, loaded and checked (docs/formats.md section 1).",
                         made_by_the_module_only())
      .def_static("from_yaml", &from_yaml, py::arg("text"), py::arg("name") = "<string>",
                  "The scenario in YAML text; `name` stands for the file in messages.")
      .def_property_readonly(
          "name", [](const PyScenario& s) { return s.loaded->scenario.name; }, "The scenario's name.")
      .def_property_readonly(
          "seed", [](const PyScenario& s) { return s.loaded->scenario.seed; },
          "The scenario's own seed, or None (plans then use itplan.DEFAULT_SEED).")
      .def_property_readonly(
          "robots", [](const PyScenario& s) { return names_of(s.loaded->scenario.robots); },
          "The robots' names, in the scenario's order.")
      .def_property_readonly(
          "tasks", [](const PyScenario& s) { return names_of(s.loaded->scenario.tasks); },
          "The tasks' names, in the scenario's order.")
      .def_property_readonly(
          "warnings",
          [](const PyScenario& s) {
            std::vector<std::string> out;
            for (const auto& d : s.loaded->warnings) out.push_back(d.str());
            return out;
          },
          "What loading warned of, as the command line prints it.")
      .def_property_readonly(
          "agent_types", [](const PyScenario& s) { return python::agent_types_of(s.loaded->scenario); },
          "name -> {terrain, footprint, speed, angular_speed, kinematics}, with the scenario file's keys.")
      .def_property_readonly(
          "placements", [](const PyScenario& s) { return python::placements_of(s.loaded->scenario); },
          "Each placement: {template, pose (x, y, theta) or None, auto {count, between} or None}; "
          "itplan.place(s).placements has every pose.")
      .def(
          "to_yaml", [](const PyScenario& s) { return io::scenario_yaml(s.loaded->scenario); },
          "The scenario as YAML that loads back to the same values (as `itplan place` writes it).")
      .def("__repr__", [](const PyScenario& s) {
        return "<itplan.Scenario '" + s.loaded->scenario.name +
               "': " + std::to_string(s.loaded->scenario.robots.size()) + " robots, " +
               std::to_string(s.loaded->scenario.tasks.size()) + " tasks>";
      });

  py::class_<PyPlan>(m, "Plan", "A plan: task flows, subtasks and the schedule (docs/formats.md section 2).",
                     made_by_the_module_only())
      .def_property_readonly(
          "status", [](const PyPlan& p) { return std::string(planner::to_string(p.planned->result.status)); },
          "'solved', 'infeasible', 'unscheduled' or 'timeout'; 'pending' in a session's history while a task "
          "has not begun.")
      .def_property_readonly(
          "seed", [](const PyPlan& p) { return p.planned->seed; }, "The seed it was planned with.")
      .def_property_readonly(
          "makespan", [](const PyPlan& p) { return p.planned->result.schedule.makespan; },
          "The schedule's last dropoff, in seconds.")
      .def_property_readonly(
          "makespan_lower_bound", [](const PyPlan& p) { return p.planned->result.stats.makespan_bound.value; },
          "Seconds no schedule of the scheduled tasks can end before (plan.json's stats.makespan_lower_bound).")
      .def(
          "to_json", [](const PyPlan& p) { return p.planned->json; },
          "The text of plan.json: equal to `itplan plan`'s for the same scenario and seed, apart from the "
          "timing figures in `stats`.")
      .def("trajectory", &trajectory, py::arg("robot"), py::arg("dt") = py::none(),
           "The robot's trajectory as a numpy array of shape (n, 4): t, x, y, theta; its waypoints, or with dt "
           "its poses every dt seconds from 0 and at the plan's end (every robot's samples at the same times).")
      .def_property_readonly(
          "horizon", [](const PyPlan& p) { return python::horizon_of(p.planned->result.schedule); },
          "The last time of any trajectory or event, in seconds: where trajectory(robot, dt) ends.")
      .def("_scene", [](const PyPlan& p) { return python::scene_of(p.planned->scenario, p.planned->result.queried); })
      .def("write_svg", &write_svg, py::arg("path"), "Writes the map with the plan, as plan.svg.")
      .def("write_html", &write_html, py::arg("path"), "Writes the animated viewer, as plan.html.")
      .def("export", &export_plan, py::arg("path"), py::arg("format") = py::none(), py::arg("rate") = 10.0,
           py::arg("max_size_mb") = run::kDefaultMaxExportBytes / 1e6,
           "Writes the plan for other tools, as `itplan export` does: .mcap (ROS 2, Foxglove), .csv "
           "trajectories (pandas), .geojson or .gpkg on the map (QGIS; in world.georef's CRS); format mcap, "
           "csv, geojson or gpkg, else from the extension. An MCAP bag estimated larger than max_size_mb is "
           "refused (OSError).")
      .def("__repr__", [](const PyPlan& p) {
        return "<itplan.Plan " + std::string(planner::to_string(p.planned->result.status)) + ", makespan " +
               std::to_string(p.planned->result.schedule.makespan) + " s>";
      });

  py::class_<PyPlanner>(m, "Planner",
                        "Builds the templates and roadmaps once (automatic placements resolved first) and answers "
                        "many queries from the robots' starts. One query at a time: a call from a second thread while "
                        "one plans raises RuntimeError.")
      .def(py::init<const PyScenario&, std::optional<std::uint64_t>>(), py::arg("scenario"),
           py::arg("seed") = py::none(), "Builds; releases the GIL, Ctrl-C stops it.")
      .def(
          "plan",
          [](py::handle self, std::optional<std::vector<py::dict>> tasks, std::optional<double> time_limit,
             const std::string& method) { return planner_of(self).plan(std::move(tasks), time_limit, method); },
          py::arg("tasks") = py::none(), py::arg("time_limit") = py::none(), py::arg("method") = "it",
          "Plans the tasks (a list of {name, start, goal, radius}; None: the scenario's own) and returns a Plan.")
      .def(
          "forget", [](py::handle self) { planner_of(self).forget(); },
          "Drops the last query's task nodes; the roadmap and its verdicts stay.")
      .def("_roadmap_graphml", [](py::handle self) { return planner_of(self).roadmap_graphml(); })
      .def("__repr__", [](py::handle self) { return planner_of(self).repr(); });

  py::class_<PySession>(m, "Session",
                        "Online operation (docs/formats.md section 9): tasks added while the fleet works, at a clock "
                        "that only moves forward. What has begun stays; the rest is replanned with each addition. "
                        "The Planner plans nothing else while the session is open (close() or a with block).")
      .def(py::init<py::object>(), py::arg("planner"))
      .def("add", &PySession::add, py::arg("tasks"), py::arg("now"), py::arg("time_limit") = py::none(),
           "Adds tasks ({name, start, goal, radius, release}; release defaults to now) at time now and returns "
           "the plan as it stands (committed and planned). Raises ValueError for tasks the scenario rejects or a "
           "name the session has; nothing changes then. Releases the GIL; Ctrl-C stops it.")
      .def("advance", &PySession::advance, py::arg("now"), "Moves the clock and commits what has begun by then.")
      .def("finish", &PySession::finish, "Commits everything planned: the history is then the whole plan.")
      .def("plan", &PySession::plan, "The plan as it stands: what is committed and what is planned.")
      .def("history", &PySession::history,
           "The committed part as a Plan: committed tasks as planned, the others 'pending' (not begun by the clock).")
      .def_property_readonly("clock", &PySession::clock, "The session's clock, in seconds.")
      .def("close", &PySession::close, "Ends the session; the Planner plans again.")
      .def("__repr__",
           [](PySession& s) {
             std::ostringstream text = core::text_stream();
             text << "<itplan.Session at clock " << s.clock() << " s>";
             return text.str();
           })
      .def("__enter__", [](py::object self) { return self; })
      .def("__exit__", [](PySession& s, py::args) { s.close(); });

  m.attr("DEFAULT_SEED") = run::kDefaultSeed;
  m.def(
      "_bench_fields",
      [](const std::string& text, const std::string& name, std::uint64_t seed, const std::string& method) {
        const planner::Method chosen = method_of(method);
        return input_errors_as_python([&] {
          py::gil_scoped_release unlocked;
          return python::bench_fields(text, name, seed, chosen);
        });
      },
      py::arg("text"), py::arg("name"), py::arg("seed"), py::arg("method"),
      "One sweep trial: the fields of `itplan bench`'s CSV row (after `scenario`).");
  m.def(
      "_bench_columns",
      [] {
        std::vector<std::pair<std::string, std::string>> columns;
        for (const run::BenchColumn& c : run::bench_columns()) columns.emplace_back(c.name, c.ompl_type);
        return columns;
      },
      "The bench CSV's columns after `scenario`, each with its type (INTEGER, REAL, BOOLEAN, ENUM; empty: text).");
  m.def("methods", &methods,
        "The planning methods, each a dict: name, aliases, summary and params (name, kind, range, default as "
        "text, description), as `itplan methods` lists them.");
  m.def("place", &place, py::arg("scenario"), py::arg("seed") = py::none(),
        "The scenario with its automatic placements resolved, as `itplan place` writes it.");
  m.def("load", &load, py::arg("path"), "Loads and checks a scenario file; raises InputError at its line.");
  m.def("import_map", &import_map, py::arg("source"), py::kw_only(), py::arg("layer") = py::none(),
        py::arg("bbox") = py::none(), py::arg("crs") = py::none(), py::arg("simplify") = 0.0, py::arg("kind") = "land",
        py::arg("kind_field") = py::none(), py::arg("default_terrain") = "water", py::arg("classes") = py::none(),
        py::arg("name") = py::none(), py::arg("time_limit") = py::none(), py::arg("keep_origin") = false,
        "The scenario text `itplan import-map` writes for a GIS vector file, a raster or a ROS map "
        "(docs/formats.md section 6): version, name and the world in metres with world.georef. "
        "bbox is (xmin, ymin, xmax, ymax) in the source's coordinates; classes maps raster cell values "
        "(or free/occupied/unknown) to kinds. Add agent types, robots and tasks, then Scenario.from_yaml. "
        "Raises InputError naming the source, layer and feature (and line and column in a ROS map YAML), "
        "TimeoutError when time_limit seconds run out; releases the GIL, Ctrl-C stops it within a second.");
  m.def("georef", &georef, py::arg("scenario"), py::arg("points"), py::kw_only(), py::arg("from_") = "wgs84",
        py::arg("to") = "local",
        "The points ((x, y) pairs) converted between the world's frames: 'wgs84' (longitude, latitude in "
        "degrees), 'map' (world.georef's CRS) and 'local' (the world's metres); an (n, 2) numpy array. "
        "ValueError when the world has no georef, or no place on the Earth for wgs84.");
  m.def("plan", &plan, py::arg("scenario"), py::arg("seed") = py::none(), py::arg("method") = "it",
        py::arg("time_limit") = py::none(),
        "Plans every task of the scenario as `itplan plan` does (automatic placements resolved first). "
        "Releases the GIL; Ctrl-C stops it within a second.");
}
