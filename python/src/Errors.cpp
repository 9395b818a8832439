#include "Errors.hpp"

#include <itplan/io/ScenarioLoader.hpp>
#include <itplan/planner/Methods.hpp>

#include <pybind11/stl.h>

#include <cerrno>
#include <cmath>
#include <vector>

namespace itplan::python {
namespace {

PyObject* g_input_error = nullptr;         // itplan.InputError, set by __init__.py
PyObject* g_missing_file_error = nullptr;  // itplan.MissingFileError (FileNotFoundError and InputError)

}  // namespace

void set_error_classes(py::object input_error, py::object missing_file_error) {
  Py_XINCREF(input_error.ptr());
  g_input_error = input_error.ptr();
  Py_XINCREF(missing_file_error.ptr());
  g_missing_file_error = missing_file_error.ptr();
}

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

[[noreturn]] void raise_map_import_error(const maps::MapImportError& e, const std::string& source) {
  py::object cls = py::reinterpret_borrow<py::object>(g_input_error ? g_input_error : PyExc_ValueError);
  py::object error = cls(std::string(e.what()));
  error.attr("file") = py::cast(source);
  error.attr("line") = e.line() > 0 ? py::cast(e.line()) : py::none();
  error.attr("column") = e.column() > 0 ? py::cast(e.column()) : py::none();
  error.attr("message") = py::cast(e.message());
  error.attr("diagnostics") = py::cast(std::vector<std::string>{e.what()});
  PyErr_SetObject(cls.ptr(), error.ptr());
  throw py::error_already_set();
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

void check_time_limit(const std::optional<double>& time_limit) {
  if (time_limit && !(*time_limit > 0 && std::isfinite(*time_limit)))
    throw py::value_error("time_limit must be a number of seconds above 0");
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

}  // namespace itplan::python
