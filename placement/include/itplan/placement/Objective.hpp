// What a set of placements is worth: the mean, over the tasks, of the cost of
// the cheapest payload flow (drives and hand-offs) that the travel-time
// tables allow. One evaluation is a Dijkstra over a handful of nodes.
// Not in the paper (automatic placement is its future work).
#pragma once

#include <itplan/placement/Stations.hpp>
#include <itplan/placement/TravelTimes.hpp>

#include <vector>

namespace itplan::placement {

// A placement: automatic (moved along its stations) or fixed (given by hand).
struct Slot {
  double handoff_cost = 0.0;
  std::vector<int> types;  // per participant
  // Automatic: the stations, sorted by u, and per station and participant a point (-1: none).
  const std::vector<Station>* stations = nullptr;
  std::vector<std::vector<int>> station_points;
  // Fixed: per participant a point.
  std::vector<int> fixed_points;
  bool automatic() const { return stations != nullptr; }
};

// A task's ends: per agent type, the points (headings) where it may pick up or drop.
struct TaskEnds {
  std::vector<std::vector<int>> start, goal;
};

// Costs beyond any plan's, finite so that optimisers can compare them.
inline constexpr double kInvalidPlacement = 1e7;  // a slot where the template does not fit
inline constexpr double kNoFlow = 1e5;            // a task no flow can serve

class PlacementObjective {
 public:
  PlacementObjective(const TravelTimes& times, std::vector<Slot> slots, std::vector<TaskEnds> tasks);

  // `u[i]`: where automatic slot i stands; a negative value leaves it out.
  double operator()(const std::vector<double>& u) const;
  // The cost of one task.
  double task_cost(std::size_t task, const std::vector<double>& u) const;

  std::size_t automatic_slots() const { return automatic_.size(); }
  const Slot& automatic_slot(std::size_t i) const { return slots_[automatic_[i]]; }

 private:
  struct Blend {
    int point[2] = {-1, -1};
    double weight[2] = {0.0, 0.0};
  };
  // Per slot and participant, its point as a blend of two stations; false when it does not fit.
  bool blends(const std::vector<double>& u, std::vector<std::vector<Blend>>& out) const;
  double between(const Blend& a, const Blend& b) const;
  double from_ends(const std::vector<int>& ends, const Blend& b) const;

  const TravelTimes& times_;
  std::vector<Slot> slots_;
  std::vector<std::size_t> automatic_;  // slot index of each automatic slot
  std::vector<TaskEnds> tasks_;
};

}  // namespace itplan::placement
