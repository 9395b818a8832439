// The `itplan` Python module's compiled part (`itplan._itplan`): the
// bindings of the objects and functions of python/src/Objects.hpp; the
// errors' translation is in Errors.hpp. itplan/__init__.py is the public face.
#include "Execution.hpp"
#include "Objects.hpp"
#include "Views.hpp"

#include <itplan/core/Numbers.hpp>
#include <itplan/io/ScenarioWriter.hpp>
#include <itplan/run/BenchRow.hpp>
#include <itplan/run/Execute.hpp>
#include <itplan/run/Export.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <sstream>

namespace py = pybind11;
using namespace itplan;
using namespace itplan::python;  // NOLINT(google-build-using-namespace): the objects this file binds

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
  m.def("_set_input_error", &set_error_classes);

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
      .def(
          "execution",
          [](const PyPlan& p) {
            const auto& planned = *p.planned;
            const std::string text = run::plan_with_execution(planned.scenario, planned.result, planned.json);
            const py::object plan = py::module_::import("json").attr("loads")(text);
            return py::object(plan["execution"]);  // not the accessor, which would outlive the dict
          },
          "The execution graph (docs/formats.md section 11) as a dict: each robot's steps with their planned "
          "start and end, and the dependencies {robot, step, after: {robot, step}, kind}: a step may begin "
          "only once the steps it depends on have finished. What `itplan plan --execution` writes.")
      .def(
          "execute",
          [](const PyPlan& p, const py::object& delays, const py::object& breakdowns, const py::object& closures,
             const std::string& policy, std::optional<std::uint64_t> seed) {
            // Any iterable of faults; a lone string is one fault.
            auto listed = [](const py::object& o) {
              return py::isinstance<py::str>(o) ? py::list(py::make_tuple(o)) : py::list(o);
            };
            return execute_planned(*p.planned, delays, listed(breakdowns), listed(closures), policy, seed);
          },
          py::kw_only(), py::arg("delays") = py::none(), py::arg("breakdowns") = py::tuple(),
          py::arg("closures") = py::tuple(), py::arg("policy") = run::kDefaultExecutionPolicy,
          py::arg("seed") = py::none(),
          "The plan executed by its execution graph under faults, as `itplan execute` does (docs/formats.md "
          "section 11): delays 'RATE:MIN:MAX' or (rate, min, max), breakdowns 'ROBOT@T[:DURATION]' or (robot, t[, "
          "duration]), closures 'PLACEMENT@T1:T2' or (placement, t1, t2), policy 'reorder' or 'keep'. Returns "
          "{'summary': summary.json, 'history': the executed plan.json, 'faults': [{robot, kind, start, end, "
          "where}]}; ValueError for a bad fault.")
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
      .def("report", &PySession::report, py::arg("robot"), py::arg("t"), py::arg("pose"),
           "The robot (by name) is at pose [x, y, theta] at time t: late from where it was planned to be there. "
           "Returns the plan as it stands; ValueError, nothing changed, for a pose off its way.")
      .def_property("late_tolerance", &PySession::late_tolerance, &PySession::set_late_tolerance,
                    "Seconds a reported robot may be late and count as on time (no replanning); at least the "
                    "schedule's time step, the default.")
      .def("robot_down", &PySession::robot_down, py::arg("robot"), py::arg("t"), py::arg("until") = py::none(),
           "The robot stops where it is at t until `until` (None: for good); its tasks not begun go to others. "
           "Returns the plan as it stands.")
      .def("robot_up", &PySession::robot_up, py::arg("robot"), py::arg("t"),
           "The robot, down, works again from t. Returns the plan as it stands.")
      .def("close", &PySession::close_placement, py::arg("placement"), py::arg("from_"), py::arg("until"),
           "No hand-off may begin at the placement (its index) from `from_` until `until`: those committed there "
           "wait, those planned meanwhile go elsewhere. Returns the plan as it stands. (close() without "
           "arguments ends the session.)")
      .def_property_readonly("down", &PySession::down, "Robots down, by name: until when (None: for good).")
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
