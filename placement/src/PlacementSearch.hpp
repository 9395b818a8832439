// The searches over automatic placements' positions (placement/src/AutoPlacement.cpp
// runs them): an evaluation counter that keeps the best points seen, the
// NLopt optimisation (NloptSearch.cpp, the only file that sees NLopt), and
// the searches over stations (StationSearches.cpp).
#pragma once

#include <itplan/core/StopCondition.hpp>
#include <itplan/placement/AutoPlacement.hpp>
#include <itplan/placement/Objective.hpp>
#include <itplan/placement/Stations.hpp>

#include <cstdint>
#include <utility>
#include <vector>

namespace itplan::placement {

// Metres along the shore that refine_on_stations looks, and polish for corner stations.
inline constexpr double kNearStations = 12.0;

// Counts evaluations, keeps the best point seen, and stops a search at the
// budget or the time limit.
struct Evaluations {
  const PlacementObjective& objective;
  const core::StopCondition& stop;
  long limit = 0;
  long count = 0;
  double best = kInvalidPlacement * 10;
  std::vector<double> best_u;
  // The best few distinct points seen, best first: the estimate's candidates for planning for real.
  std::size_t keep = 1;
  std::vector<std::pair<double, std::vector<double>>> top;

  double operator()(const std::vector<double>& u);
  void remember(double v, const std::vector<double>& u);
  // Whether the budget or the time limit is spent.
  bool spent() const { return count >= limit || stop.expired(); }
};

std::vector<const Station*> valid_stations(const Slot& slot);

// Greedy stations, then CRS2 (global, seeded) and Subplex (local) over the continuous positions.
void optimise(const PlacementObjective& objective, Evaluations& eval, double spacing, std::uint64_t seed,
              PlacementReport& report);
// Each slot in turn tries every valid station near where the best point puts it.
void refine_on_stations(const PlacementObjective& objective, Evaluations& eval);
// Every station, or every pair of stations: the best the stations allow.
void dense(const PlacementObjective& objective, Evaluations& eval);
// Valid stations drawn at random: what placing without thought gives.
void random_stations(const PlacementObjective& objective, Evaluations& eval, std::uint64_t seed);

}  // namespace itplan::placement
