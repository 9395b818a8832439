// The searches over stations (the points along a shore where a template
// fits): the evaluation counter every search shares, refining a point on
// the stations near it, all stations, and stations drawn at random.
#include "PlacementSearch.hpp"

#include <itplan/Error.hpp>
#include <itplan/core/Rng.hpp>

#include <algorithm>
#include <cmath>

namespace itplan::placement {
namespace {

constexpr double kDistinct = 3.0;  // metres along the shore between candidates planned for real

}  // namespace

double Evaluations::operator()(const std::vector<double>& u) {
  ++count;
  double v = objective(u);
  if (!std::isfinite(v)) v = kInvalidPlacement;  // NLopt fails opaquely on NaN
  if (v < best) best = v, best_u = u;
  remember(v, u);
  return v;
}

void Evaluations::remember(double v, const std::vector<double>& u) {
  if (v >= kNoFlow || (top.size() == keep && v >= top.back().first)) return;
  for (auto& [tv, tu] : top) {
    double apart = 0.0;
    for (std::size_t i = 0; i < u.size(); ++i) apart = std::max(apart, std::abs(u[i] - tu[i]));
    if (apart > kDistinct) continue;
    if (v < tv) tv = v, tu = u;  // the same place, better
    std::stable_sort(top.begin(), top.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    return;
  }
  top.emplace_back(v, u);
  std::stable_sort(top.begin(), top.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  if (top.size() > keep) top.pop_back();
}

std::vector<const Station*> valid_stations(const Slot& slot) {
  std::vector<const Station*> out;
  for (const auto& st : *slot.stations)
    if (st.valid) out.push_back(&st);
  return out;
}

// NLopt moves positions continuously, between stations; a corner station
// whose frame slid to fit a tip is a point of its own there.
void refine_on_stations(const PlacementObjective& objective, Evaluations& eval) {
  if (eval.best_u.empty()) return;
  for (int pass = 0; pass < 2; ++pass) {
    const double before = eval.best;
    for (std::size_t k = 0; k < eval.best_u.size(); ++k) {
      std::vector<double> u = eval.best_u;
      for (const Station* st : valid_stations(objective.automatic_slot(k))) {
        if (std::abs(st->u - u[k]) > kNearStations) continue;
        std::vector<double> v = u;
        v[k] = st->u;
        eval(v);
      }
    }
    if (eval.best >= before) break;
  }
}

void dense(const PlacementObjective& objective, Evaluations& eval) {
  const std::size_t dim = objective.automatic_slots();
  if (dim == 0 || dim > 2) throw UsageError("dense placement search: one or two automatic placements only");
  const auto first = valid_stations(objective.automatic_slot(0));
  const auto second = dim == 2 ? valid_stations(objective.automatic_slot(1)) : std::vector<const Station*>{nullptr};
  for (const Station* a : first) {
    eval.stop.check();
    for (const Station* b : second) {
      if (dim == 2)
        eval({a->u, b->u});
      else
        eval({a->u});
    }
  }
}

void random_stations(const PlacementObjective& objective, Evaluations& eval, std::uint64_t seed) {
  core::Rng rng(core::derive_seed(seed, core::SeedStream::random_stations));
  std::vector<double> u;
  for (std::size_t k = 0; k < objective.automatic_slots(); ++k) {
    const auto valid = valid_stations(objective.automatic_slot(k));
    u.push_back(valid[rng.below(valid.size())]->u);
  }
  eval(u);
}

}  // namespace itplan::placement
