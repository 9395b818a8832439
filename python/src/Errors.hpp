// How the library's errors and Python's meet in the module (python/src/):
// itplan.InputError with its place in the file, work run off the GIL that
// Ctrl-C cancels, and the checks of what Python passes in.
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/io/Diagnostic.hpp>
#include <itplan/maps/MapImport.hpp>
#include <itplan/placement/AutoPlacement.hpp>
#include <itplan/planner/Status.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>
#include <itplan/scenario/Task.hpp>

#include <pybind11/pybind11.h>

#include <chrono>
#include <future>
#include <optional>
#include <string>

namespace itplan::python {

namespace py = pybind11;

// itplan.InputError and itplan.MissingFileError, as __init__.py sets them.
void set_error_classes(py::object input_error, py::object missing_file_error);

// Raises itplan.InputError with the first problem's place and every problem in its text.
[[noreturn]] void raise_input_error(const io::InputError& e);
// Raises itplan.InputError for a map source itplan cannot use: `file` the
// source, `line` and `column` where a ROS map YAML has them.
[[noreturn]] void raise_map_import_error(const maps::MapImportError& e, const std::string& source);

template <class F>
auto input_errors_as_python(F&& f) {
  try {
    return f();
  } catch (const io::InputError& e) {
    raise_input_error(e);
  }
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

// What Python passes in, checked: a method's name (planner/Methods.hpp), a
// time limit, tasks[i] of a list.
planner::Method method_of(const std::string& name);
void check_time_limit(const std::optional<double>& time_limit);
scenario::Task task_of(const py::dict& t, std::size_t i, double release);

}  // namespace itplan::python
