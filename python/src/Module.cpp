// The `itplan` Python module's compiled part (`itplan._itplan`): scenarios,
// plans and the library's errors; itplan/__init__.py is the public face.
#include "Planning.hpp"

#include <itplan/io/Diagnostic.hpp>
#include <itplan/placement/AutoPlacement.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <future>
#include <memory>

namespace py = pybind11;
using namespace itplan;

namespace {

// A scenario as loaded: the model, its free spaces and where each key is in its text.
struct PyScenario {
  std::shared_ptr<const io::LoadedScenario> loaded;
};

struct PyPlan {
  std::shared_ptr<const python::PlannedScenario> planned;
};

PyObject* g_input_error = nullptr;  // itplan.InputError, set by __init__.py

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
  py::object cls = py::reinterpret_borrow<py::object>(g_input_error ? g_input_error : PyExc_ValueError);
  py::object error = cls(text);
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

PyScenario load(const std::string& path) {
  return input_errors_as_python([&] {
    py::gil_scoped_release unlocked;
    return PyScenario{std::make_shared<const io::LoadedScenario>(io::load_scenario_file(path))};
  });
}

PyScenario from_yaml(const std::string& text, const std::string& name) {
  return input_errors_as_python([&] {
    py::gil_scoped_release unlocked;
    return PyScenario{std::make_shared<const io::LoadedScenario>(io::load_scenario_text(text, name))};
  });
}

// Plans on a thread of its own while this one, the GIL released, looks for
// Ctrl-C ten times a second: a KeyboardInterrupt cancels the plan within one.
PyPlan plan(const PyScenario& s, std::optional<std::uint64_t> seed, const std::string& method_name,
            std::optional<double> time_limit) {
  const std::optional<planner::Method> method = planner::method_from_string(method_name);
  if (!method) throw py::value_error("method must be 'it' or 'tmp', not '" + method_name + "'");
  if (time_limit && !(*time_limit > 0 && std::isfinite(*time_limit)))
    throw py::value_error("time_limit must be a number of seconds above 0");
  const geometry::CancelToken cancel;
  auto loaded = s.loaded;
  std::future<python::PlannedScenario> planning =
      std::async(std::launch::async, [=] { return python::plan_loaded(*loaded, seed, *method, time_limit, cancel); });
  {
    py::gil_scoped_release unlocked;
    while (planning.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready) {
      py::gil_scoped_acquire locked;
      if (PyErr_CheckSignals() != 0) {
        cancel.cancel();
        py::gil_scoped_release again;
        planning.wait();
        py::gil_scoped_acquire back;
        throw py::error_already_set();
      }
    }
  }
  try {
    return PyPlan{std::make_shared<const python::PlannedScenario>(planning.get())};
  } catch (const io::InputError& e) {
    raise_input_error(e);
  } catch (const geometry::Stopped& e) {
    if (e.reason == geometry::StopReason::time_limit) {
      PyErr_SetString(PyExc_TimeoutError, "the time limit ran out while placing templates");
      throw py::error_already_set();
    }
    throw;
  } catch (const placement::PlacementError& e) {
    throw py::value_error(e.what());
  }
}

py::array_t<double> trajectory(const PyPlan& p, const std::string& robot) {
  const auto& robots = p.planned->scenario.robots;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i].name != robot) continue;
    const auto& points = p.planned->result.schedule.robots.at(i).points();
    py::array_t<double> out({static_cast<py::ssize_t>(points.size()), static_cast<py::ssize_t>(4)});
    auto a = out.mutable_unchecked<2>();
    for (std::size_t k = 0; k < points.size(); ++k) {
      a(k, 0) = points[k].t;
      a(k, 1) = points[k].pose.x;
      a(k, 2) = points[k].pose.y;
      a(k, 3) = points[k].pose.theta;
    }
    return out;
  }
  throw py::key_error("no robot '" + robot + "' in the scenario");
}

}  // namespace

PYBIND11_MODULE(_itplan, m) {
  m.doc() = "The compiled part of itplan; use the itplan package.";
  m.def("_set_input_error", [](py::object cls) {
    Py_XINCREF(cls.ptr());
    g_input_error = cls.ptr();
  });

  py::class_<PyScenario>(m, "Scenario", "A scenario, loaded and checked (docs/formats.md section 1).")
      .def_static("from_yaml", &from_yaml, py::arg("text"), py::arg("name") = "<string>",
                  "The scenario in YAML text; `name` stands for the file in messages.")
      .def_property_readonly(
          "name", [](const PyScenario& s) { return s.loaded->scenario.name; }, "The scenario's name.")
      .def_property_readonly(
          "robots",
          [](const PyScenario& s) {
            std::vector<std::string> out;
            for (const auto& r : s.loaded->scenario.robots) out.push_back(r.name);
            return out;
          },
          "The robots' names, in the scenario's order.")
      .def_property_readonly(
          "tasks",
          [](const PyScenario& s) {
            std::vector<std::string> out;
            for (const auto& t : s.loaded->scenario.tasks) out.push_back(t.name);
            return out;
          },
          "The tasks' names, in the scenario's order.")
      .def_property_readonly(
          "warnings",
          [](const PyScenario& s) {
            std::vector<std::string> out;
            for (const auto& d : s.loaded->warnings) out.push_back(d.str());
            return out;
          },
          "What loading warned of, as the command line prints it.")
      .def("__repr__", [](const PyScenario& s) {
        return "<itplan.Scenario '" + s.loaded->scenario.name +
               "': " + std::to_string(s.loaded->scenario.robots.size()) + " robots, " +
               std::to_string(s.loaded->scenario.tasks.size()) + " tasks>";
      });

  py::class_<PyPlan>(m, "Plan", "A plan: task flows, subtasks and the schedule (docs/formats.md section 2).")
      .def_property_readonly(
          "status", [](const PyPlan& p) { return std::string(planner::to_string(p.planned->result.status)); },
          "'solved', 'infeasible', 'unscheduled' or 'timeout'.")
      .def_property_readonly(
          "seed", [](const PyPlan& p) { return p.planned->seed; }, "The seed it was planned with.")
      .def_property_readonly(
          "makespan", [](const PyPlan& p) { return p.planned->result.schedule.makespan; },
          "The schedule's last dropoff, in seconds.")
      .def(
          "to_json", [](const PyPlan& p) { return p.planned->json; },
          "The text of plan.json: equal to `itplan plan`'s for the same scenario and seed, apart from the "
          "timing figures in `stats`.")
      .def("trajectory", &trajectory, py::arg("robot"),
           "The robot's trajectory as a numpy array of shape (n, 4): t, x, y, theta.")
      .def("__repr__", [](const PyPlan& p) {
        return "<itplan.Plan " + std::string(planner::to_string(p.planned->result.status)) + ", makespan " +
               std::to_string(p.planned->result.schedule.makespan) + " s>";
      });

  m.def("load", &load, py::arg("path"), "Loads and checks a scenario file; raises InputError at its line.");
  m.def("plan", &plan, py::arg("scenario"), py::arg("seed") = py::none(), py::arg("method") = "it",
        py::arg("time_limit") = py::none(),
        "Plans every task of the scenario as `itplan plan` does (automatic placements resolved first). "
        "Releases the GIL; Ctrl-C stops it within a second.");
}
