// Over random rivers, a smoothed plan's cost is never above its searched
// path's, and smoothing never changes the search (search/PathSmoothing.hpp
// through the planner).
#include "support/Planning.hpp"
#include "support/RandomWorlds.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

namespace itplan::test {
namespace {

RC_GTEST_PROP(PathSmoothingProperties, APlansCostIsNeverAboveItsSearchedPath, ()) {
  const std::string text = random_river();
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1000);
  const Planned smooth = plan_scenario(text, seed);
  const Planned raw =
      plan_scenario(replaced(text, "planner: {samples: 250}", "planner: {samples: 250, smoothing: false}"), seed);
  RC_ASSERT(smooth.result.status == raw.result.status);
  if (smooth.result.status != planner::Status::solved) return;
  const auto& a = smooth.result.tasks[0];
  const auto& b = raw.result.tasks[0];
  // The same search either way; smoothing only shortens what is written.
  RC_ASSERT(std::abs(a.roadmap_cost - b.roadmap_cost) < 1e-9);
  RC_ASSERT(std::abs(planned_cost(b) - b.roadmap_cost) < 1e-6);
  RC_ASSERT(planned_cost(a) <= a.roadmap_cost + 1e-9);
  if (!smooth.check.ok()) RC_FAIL(smooth.check.str());
}

}  // namespace
}  // namespace itplan::test
