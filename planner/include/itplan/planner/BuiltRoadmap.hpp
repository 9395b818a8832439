// What a Planner's build() made (templates, the combined roadmap and what
// task searches keep between queries), and the lease that lets one query
// context at a time extend it with its task nodes. A batch plan takes the
// lease for the query; an online session for its whole life, so plan() or
// forget() while a session is open is refused (UsageError) rather than
// rewinding the vertices the session's schedule stands on.
#pragma once

#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/planner/PlanResult.hpp>
#include <itplan/scenario/Scenario.hpp>
#include <itplan/search/LatticeJoins.hpp>
#include <itplan/search/StaffedComponents.hpp>
#include <itplan/search/TaskNodes.hpp>
#include <itplan/templates/CombinedRoadmap.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace itplan::planner {

struct BuiltRoadmap {
  scenario::Scenario scenario;
  std::vector<geometry::FreeSpace> spaces;  // one per agent type, in order
  std::uint64_t seed = 0;
  std::vector<templates::BuiltTemplate> templates;
  templates::CombinedRoadmap combined;
  graph::Roadmap::Mark as_built{};            // the combined roadmap as build() left it
  std::vector<search::TaskNodes> task_nodes;  // by task of the current (or last) query
  PlanStats build_stats;
  std::optional<double> payload_speed;  // the A* bound's speed; none without one
  search::StaffedComponents staffed;    // which layer components task flows may enter
  search::LatticeJoins lattice_joins;   // car layers' unjoined hand-off poses, searched on their lattices
  bool built = false;
  bool leased = false;  // a query context holds it (RoadmapLease)

  // Drops the query's task nodes and lattice ways; the roadmap and its verdicts stay.
  void forget();
};

class RoadmapLease {
 public:
  // What stays in the roadmap when the lease ends: a batch query's task
  // nodes (Planner::roadmap() shows them until the next forget()), or
  // nothing (a session's go with it).
  enum class OnReturn { keep_task_nodes, forget };

  // Takes the built roadmap, rewound to as built. UsageError when it is not
  // built, or another lease holds it.
  RoadmapLease(BuiltRoadmap& built, OnReturn on_return);
  RoadmapLease(RoadmapLease&& other) noexcept;
  RoadmapLease& operator=(RoadmapLease&&) = delete;
  RoadmapLease(const RoadmapLease&) = delete;
  RoadmapLease& operator=(const RoadmapLease&) = delete;
  ~RoadmapLease();

  BuiltRoadmap& operator*() const { return *built_; }
  BuiltRoadmap* operator->() const { return built_; }

 private:
  BuiltRoadmap* built_;
  OnReturn on_return_;
};

}  // namespace itplan::planner
