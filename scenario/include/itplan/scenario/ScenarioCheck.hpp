// Checks a scenario against every rule of docs/formats.md section 1 that does not
// depend on how it was written down, so a scenario built in C++ is checked as
// strictly as one loaded from a file. Problems name the key path of what is
// wrong (`robots[2].start`), which the loader turns into a file position.
// Paper: Section III (what a well-posed problem is), checked.
#pragma once

#include <itplan/Error.hpp>
#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/scenario/Scenario.hpp>

#include <string>
#include <vector>

namespace itplan::scenario {

// Limits that keep any accepted input from exhausting memory or time.
struct ScenarioLimits {
  static constexpr double max_coordinate = 1e6;   // |x|, |y| in metres
  static constexpr long max_samples = 1'000'000;  // planner.samples
  static constexpr long max_k = 1'000;            // planner.k
  // planner.samples x planner.k: a layer holds up to this many motions
  // (about 0.6 GB of roadmap), whichever of the two is large.
  static constexpr long max_neighbour_slots = 10'000'000;
  static constexpr long max_template_samples = 100'000;       // planner.template_samples
  static constexpr long max_improvement_iterations = 10'000;  // planner.improvement.iterations
  static constexpr long max_auto_count = 1'000;               // placements[*].auto.count
  static constexpr double max_steps_per_edge = 1e7;           // bounds diagonal / resolution
  // The same for a scenario with a car type (dubins, reeds_shepp), whose
  // paths are written one pose per resolution along their curves.
  static constexpr double max_car_steps_per_edge = 1e5;
  static constexpr std::size_t max_polygon_points = 100'000;
  // Any time in seconds (a release, the online clock): about three years,
  // where a double still resolves microseconds.
  static constexpr double max_time = 1e8;
};

enum class Severity { warning, error };

struct Problem {
  Severity severity = Severity::error;
  std::string path;     // key path, e.g. "robots[2].start"
  std::string message;  // what was expected and what was found
};

struct ScenarioCheck {
  std::vector<Problem> problems;
  // One per agent type, in the scenario's order, when the world is well formed
  // (otherwise empty): built once here, reused by planning.
  std::vector<geometry::FreeSpace> free_spaces;

  bool ok() const;
};

ScenarioCheck check_scenario(const Scenario& scenario);

// The rules of the scenario's `tasks` applied to other tasks, for a scenario
// check_scenario accepted: names of their own, points in the bounds, radii
// above 0; with `free_spaces` (the scenario's, one per agent type, as
// check_scenario built them), points some type can stand near. Paths are
// "tasks[i].radius", indices into `tasks`.
std::vector<Problem> check_tasks(const Scenario& scenario, const std::vector<Task>& tasks,
                                 const std::vector<geometry::FreeSpace>* free_spaces = nullptr);

// A scenario (or a query's tasks) that the checks reject; every problem with
// its key path, and all of them in what().
class InvalidScenario : public InputError {
 public:
  explicit InvalidScenario(std::vector<Problem> problems);
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Problem> problems_;
};

}  // namespace itplan::scenario
