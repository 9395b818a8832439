#include "Objects.hpp"

#include "Views.hpp"

#include <itplan/io/PlanWriter.hpp>
#include <itplan/io/ScenarioWriter.hpp>
#include <itplan/maps/Georef.hpp>
#include <itplan/planner/Methods.hpp>
#include <itplan/render/Picture.hpp>
#include <itplan/run/Export.hpp>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <cstring>

namespace itplan::python {
namespace {

// Plans and scenarios come only from the module's functions. Python's own
// `Plan.__new__(Plan)` would make an instance whose C++ value pybind11
// allocates lazily and never constructs: refused instead.
PyObject* refuse_new(PyTypeObject* type, PyObject*, PyObject*) {
  const char* name = std::strrchr(type->tp_name, '.');  // "itplan._itplan.Plan"
  PyErr_Format(PyExc_TypeError, "itplan.%s objects cannot be made directly; they come from itplan's functions",
               name ? name + 1 : type->tp_name);
  return nullptr;
}

}  // namespace

py::custom_type_setup made_by_the_module_only() {
  return py::custom_type_setup([](PyHeapTypeObject* heap) { heap->ht_type.tp_new = &refuse_new; });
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

PyPlan plan(const PyScenario& s, std::optional<std::uint64_t> seed, const std::string& method_name,
            std::optional<double> time_limit) {
  const planner::Method method = method_of(method_name);
  check_time_limit(time_limit);
  const core::CancelToken cancel;
  auto loaded = s.loaded;
  return PyPlan{std::make_shared<const python::PlannedScenario>(
      run_interruptibly(cancel, [=] { return python::plan_loaded(*loaded, seed, method, time_limit, cancel); }))};
}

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
    raise_map_import_error(e, o.source);
  }
}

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

PyPlan plan_of(const planner::Planner& planner, planner::PlanResult result) {
  auto out = std::make_shared<python::PlannedScenario>();
  out->scenario = planner.scenario();
  out->scenario.tasks = result.queried;
  out->seed = planner.seed();
  out->json = io::plan_json(out->scenario, result, out->seed);
  out->result = std::move(result);
  return PyPlan{std::move(out)};
}

PyPlanner& planner_of(py::handle self) {
  auto* instance = reinterpret_cast<py::detail::instance*>(self.ptr());
  if (!instance->get_value_and_holder(py::detail::get_type_info(typeid(PyPlanner))).holder_constructed()) {
    PyErr_SetString(PyExc_TypeError,
                    "this itplan.Planner was never initialised; make one with itplan.Planner(scenario)");
    throw py::error_already_set();
  }
  return py::cast<PyPlanner&>(self);
}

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

}  // namespace itplan::python
