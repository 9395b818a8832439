// The NLopt glue of automatic placement: CRS2 (global, seeded) then Subplex
// (local) over the slots' continuous positions along their shores, from a
// greedy start on the stations. Nothing else in itplan includes NLopt.
#include "PlacementSearch.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>

namespace itplan::placement {
namespace {

constexpr double kCoarsePairs = 2500;  // station pairs the start tries for the first two slots

// NLopt's objective: a forced stop at the budget or the time limit.
double call(const std::vector<double>& u, std::vector<double>&, void* self) {
  auto& e = *static_cast<Evaluations*>(self);
  if (e.spent()) throw nlopt::forced_stop();
  return e(u);
}

}  // namespace

void optimise(const PlacementObjective& objective, Evaluations& eval, double spacing, std::uint64_t seed,
              PlacementReport& report) {
  const std::size_t dim = objective.automatic_slots();
  if (dim == 0) {  // nothing to move: the fixed placements' worth
    report.greedy_objective = eval({});
    return;
  }
  // Start: the first two slots from a coarse grid of station pairs (alone, one
  // dock often serves no flow at all, so greedy choices would be blind), then
  // each further slot in turn at its best station, the later ones left out.
  std::vector<double> u(dim, -1.0);
  std::size_t placed = 0;
  if (dim >= 2) {
    const auto a = valid_stations(objective.automatic_slot(0));
    const auto b = valid_stations(objective.automatic_slot(1));
    const std::size_t stride = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(a.size() * b.size()) / kCoarsePairs))));
    double best = kInvalidPlacement * 10;
    std::pair<double, double> best_pair{a.front()->u, b.front()->u};
    for (std::size_t i = 0; i < a.size(); i += stride) {
      eval.stop.check();
      for (std::size_t j = 0; j < b.size(); j += stride) {
        u[0] = a[i]->u;
        u[1] = b[j]->u;
        const double v = objective(u);
        if (v < best) best = v, best_pair = {u[0], u[1]};
      }
    }
    u[0] = best_pair.first;
    u[1] = best_pair.second;
    placed = 2;
  }
  for (std::size_t k = placed; k < dim; ++k) {
    double best = kInvalidPlacement * 10, best_u = 0.0;
    for (const Station* st : valid_stations(objective.automatic_slot(k))) {
      u[k] = st->u;
      const double v = objective(u);
      if (v < best) best = v, best_u = st->u;
    }
    u[k] = best_u;
    eval.stop.check();
  }
  report.greedy_objective = eval(u);

  std::vector<double> lower(dim, 0.0), upper(dim);
  for (std::size_t k = 0; k < dim; ++k) upper[k] = objective.automatic_slot(k).stations->back().u;
  try {
    nlopt::srand(seed);
    nlopt::opt global(nlopt::GN_CRS2_LM, static_cast<unsigned>(dim));
    global.set_lower_bounds(lower);
    global.set_upper_bounds(upper);
    global.set_min_objective(&call, &eval);
    global.set_maxeval(static_cast<int>(eval.limit * 3 / 4));
    std::vector<double> x = u;
    double f = 0.0;
    global.optimize(x, f);
    nlopt::opt local(nlopt::LN_SBPLX, static_cast<unsigned>(dim));
    local.set_lower_bounds(lower);
    local.set_upper_bounds(upper);
    local.set_min_objective(&call, &eval);
    local.set_xtol_abs(spacing / 20);
    local.set_maxeval(static_cast<int>(eval.limit / 4));
    x = eval.best_u;
    local.optimize(x, f);
  } catch (const nlopt::forced_stop&) {
    // The budget or the time limit: keep the best seen.
  } catch (const std::exception&) {
    report.fallback = true;  // NLopt gave up (roundoff, bad input): keep the best seen, the greedy start at worst
  }
}

}  // namespace itplan::placement
