// The method registry's table. Both methods plan over the same roadmaps, so
// they share the roadmap's parameters; the rest only Interaction Templates
// reads (the baseline drives its paths as found, in the task order, once).
#include <itplan/Error.hpp>
#include <itplan/core/Numbers.hpp>
#include <itplan/planner/Methods.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include <charconv>
#include <cmath>
#include <system_error>

namespace itplan::planner {
namespace {

using scenario::PlannerSettings;
using Limits = scenario::ScenarioLimits;

[[noreturn]] void expected(std::string_view value, const char* what) {
  throw UsageError("expected " + std::string(what) + ", found '" + std::string(value) + "'");
}

long integer_in(std::string_view value, long low, long high, const char* what) {
  long v = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc() || end != value.data() + value.size() || v < low || v > high) expected(value, what);
  return v;
}

bool boolean(std::string_view value) {
  if (value == "true") return true;
  if (value == "false") return false;
  expected(value, "true or false");
}

std::string text(bool b) { return b ? "true" : "false"; }

// One of two words: `search` and `insertion` take their values by name.
template <class T>
T one_of(std::string_view value, const char* a, T as_a, const char* b, T as_b) {
  if (value == a) return as_a;
  if (value == b) return as_b;
  expected(value, (std::string(a) + " or " + b).c_str());
}

const MethodParam kSamples{"samples",
                           "integer",
                           "1 to 1000000",
                           "PRM samples per agent type",
                           [](const PlannerSettings& s) { return std::to_string(s.prm.samples); },
                           [](PlannerSettings& s, std::string_view v) {
                             s.prm.samples = integer_in(v, 1, Limits::max_samples, "1 to 1000000");
                           }};
const MethodParam kK{
    "k",
    "integer",
    "1 to 1000",
    "nearest neighbours tried per sample",
    [](const PlannerSettings& s) { return std::to_string(s.prm.k); },
    [](PlannerSettings& s, std::string_view v) { s.prm.k = integer_in(v, 1, Limits::max_k, "1 to 1000"); }};
const MethodParam kTemplateSamples{
    "template_samples",
    "integer",
    "1 to 100000",
    "PRM samples per participant when a template is built",
    [](const PlannerSettings& s) { return std::to_string(s.templates.template_samples); },
    [](PlannerSettings& s, std::string_view v) {
      s.templates.template_samples = integer_in(v, 1, Limits::max_template_samples, "1 to 100000");
    }};
const MethodParam kResolution{"resolution",
                              "real",
                              "above 0",
                              "edge validation step, metres",
                              [](const PlannerSettings& s) { return core::exact_text(s.prm.resolution); },
                              [](PlannerSettings& s, std::string_view v) {
                                double d = 0.0;
                                const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), d);
                                if (ec != std::errc() || end != v.data() + v.size() || !std::isfinite(d) || d <= 0.0)
                                  expected(v, "a number above 0");
                                s.prm.resolution = d;
                              }};
const MethodParam kSearch{"search",
                          "choice",
                          "astar | dijkstra",
                          "the best-first search of the roadmaps",
                          [](const PlannerSettings& s) {
                            return std::string(s.search == graph::SearchAlgorithm::astar ? "astar" : "dijkstra");
                          },
                          [](PlannerSettings& s, std::string_view v) {
                            s.search = one_of(v, "astar", graph::SearchAlgorithm::astar, "dijkstra",
                                              graph::SearchAlgorithm::dijkstra);
                          }};
const MethodParam kSmoothing{"smoothing",
                             "boolean",
                             "true | false",
                             "shorten and smooth the subtasks' paths",
                             [](const PlannerSettings& s) { return text(s.smoothing); },
                             [](PlannerSettings& s, std::string_view v) { s.smoothing = boolean(v); }};
const MethodParam kDetours{"detours",
                           "boolean",
                           "true | false",
                           "carriers may leave their paths to let others pass",
                           [](const PlannerSettings& s) { return text(s.detours); },
                           [](PlannerSettings& s, std::string_view v) { s.detours = boolean(v); }};
const MethodParam kInsertion{"insertion",
                             "choice",
                             "regret | order",
                             "which task the coordinator tries next",
                             [](const PlannerSettings& s) {
                               return std::string(s.insertion == scenario::Insertion::regret ? "regret" : "order");
                             },
                             [](PlannerSettings& s, std::string_view v) {
                               s.insertion = one_of(v, "regret", scenario::Insertion::regret, "order",
                                                    scenario::Insertion::order);
                             }};
const MethodParam kImprovement{"improvement.iterations",
                               "integer",
                               "0 to 10000",
                               "candidate schedules of the improvement loop",
                               [](const PlannerSettings& s) { return std::to_string(s.improvement_iterations); },
                               [](PlannerSettings& s, std::string_view v) {
                                 s.improvement_iterations =
                                     integer_in(v, 0, Limits::max_improvement_iterations, "0 to 10000");
                               }};

}  // namespace

const std::vector<MethodInfo>& registered_methods() {
  static const std::vector<MethodInfo> methods{
      {Method::it,
       "it",
       {},
       "Interaction Templates: one search of the combined roadmap per task, an auction, a coordinated schedule",
       {kSamples, kK, kTemplateSamples, kResolution, kSearch, kSmoothing, kDetours, kInsertion, kImprovement}},
      {Method::ffrob,
       "tmp",
       {"ffrob"},
       "the FFRob-style task-and-motion baseline over the same roadmaps, tasks in order",
       {kSamples, kK, kTemplateSamples, kResolution, kSearch}},
  };
  return methods;
}

const MethodInfo* find_method(std::string_view name) {
  for (const MethodInfo& m : registered_methods()) {
    if (m.name == name) return &m;
    for (const std::string& alias : m.aliases)
      if (alias == name) return &m;
  }
  return nullptr;
}

const MethodInfo& method_info(Method method) {
  for (const MethodInfo& m : registered_methods())
    if (m.method == method) return m;
  throw UsageError("no method is registered for this value");
}

const MethodParam* find_param(const MethodInfo& method, std::string_view name) {
  for (const MethodParam& p : method.params)
    if (p.name == name) return &p;
  return nullptr;
}

void set_param(const MethodInfo& method, PlannerSettings& settings, std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos) throw UsageError("expected NAME=VALUE, found '" + std::string(assignment) + "'");
  const std::string_view name = assignment.substr(0, eq);
  const MethodParam* param = find_param(method, name);
  if (!param) {
    std::string names;
    for (const MethodParam& p : method.params) names += (names.empty() ? "" : ", ") + p.name;
    throw UsageError("method '" + method.name + "' has no parameter '" + std::string(name) + "' (it has " + names +
                     ")");
  }
  try {
    param->set(settings, assignment.substr(eq + 1));
  } catch (const UsageError& e) {
    throw UsageError(std::string(name) + ": " + e.what());
  }
}

}  // namespace itplan::planner
