#include <itplan/placement/AutoPlacement.hpp>

#include <itplan/geometry/Rng.hpp>
#include <itplan/placement/Objective.hpp>
#include <itplan/placement/Stations.hpp>
#include <itplan/placement/TravelTimes.hpp>
#include <itplan/templates/CombinedRoadmap.hpp>

#include <nlopt.hpp>

#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

namespace itplan::placement {
namespace {

constexpr int kHeadings = 8;  // poses tried at each task point, as the task nodes do

// The stations of one template along one kind of boundary.
struct Group {
  int template_index = -1;
  std::unique_ptr<ShoreCoordinate> shore;
  std::vector<Station> stations;
  TemplateWays ways;
};

std::vector<int> end_points(TravelTimes& times, int type, const geometry::Point2& p) {
  std::vector<int> out;
  for (int h = 0; h < kHeadings; ++h) {
    const int id = times.add_pose(type, {p.x(), p.y(), h * 2.0 * std::numbers::pi / kHeadings});
    if (id >= 0) out.push_back(id);
  }
  return out;
}

// Counts evaluations, keeps the best point seen, and stops NLopt at the budget or the time limit.
struct Evaluations {
  const PlacementObjective& objective;
  const geometry::StopCondition& stop;
  long limit = 0;
  long count = 0;
  double best = kInvalidPlacement * 10;
  std::vector<double> best_u;

  double operator()(const std::vector<double>& u) {
    ++count;
    double v = objective(u);
    if (!std::isfinite(v)) v = kInvalidPlacement;  // NLopt fails opaquely on NaN
    if (v < best) best = v, best_u = u;
    return v;
  }
  static double call(const std::vector<double>& u, std::vector<double>&, void* self) {
    auto& e = *static_cast<Evaluations*>(self);
    if (e.count >= e.limit || e.stop.expired()) throw nlopt::forced_stop();
    return e(u);
  }
};

}  // namespace

PlacementReport place_templates(const search::Scenario& scenario, const std::vector<geometry::FreeSpace>& spaces,
                                std::uint64_t seed, const PlacementOptions& options,
                                const geometry::StopCondition& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  PlacementReport report;
  const double resolution = scenario.planner.prm.resolution;
  const double spacing = options.spacing > 0 ? options.spacing : 0.5;

  // Stations for every (template, boundary) an automatic placement asks for.
  std::map<std::tuple<int, std::string, std::string>, Group> groups;
  std::vector<Group*> group_of(scenario.placements.size(), nullptr);
  for (std::size_t i = 0; i < scenario.placements.size(); ++i) {
    const auto& p = scenario.placements[i];
    if (!p.automatic) continue;
    const auto* spec = scenario.find_template(p.template_name);
    const int t = static_cast<int>(spec - scenario.templates.data());
    const auto key = std::make_tuple(t, p.automatic->between[0], p.automatic->between[1]);
    auto [it, fresh] = groups.try_emplace(key);
    Group& g = it->second;
    if (fresh) {
      stop.check();
      g.template_index = t;
      geometry::Rng rng(geometry::derive_seed(seed, 2000 + static_cast<std::uint64_t>(t)));  // as the planner builds it
      g.ways = template_ways(templates::build_template(*spec, scenario.agent_types,
                                                       scenario.planner.templates.template_samples, scenario.planner.prm,
                                                       rng));
      g.shore = std::make_unique<ShoreCoordinate>(
          extract_shorelines(scenario.world, p.automatic->between[0], p.automatic->between[1]));
      const std::string boundary = "the boundary from " + p.automatic->between[0] + " into " + p.automatic->between[1];
      if (g.shore->lines().empty())
        throw PlacementError(static_cast<int>(i), "placements[" + std::to_string(i) + "]: the world has no " + boundary);
      g.stations = stations_along(*g.shore, spacing, g.ways, spaces, resolution);
      report.stations += static_cast<long>(g.stations.size());
      report.shoreline_length += g.shore->length();
      for (const auto& s : g.stations) report.valid_stations += s.valid;
      if (std::none_of(g.stations.begin(), g.stations.end(), [](const Station& s) { return s.valid; }))
        throw PlacementError(static_cast<int>(i), "placements[" + std::to_string(i) + "]: template '" + spec->name +
                                                      "' fits nowhere along " + boundary + " (" +
                                                      std::to_string(g.stations.size()) + " places tried, " +
                                                      std::to_string(static_cast<long>(g.shore->length())) + " m)");
    }
    group_of[i] = &g;
  }

  // Travel times between every station's interaction poses, the fixed placements' and the tasks' ends.
  TravelTimes times(scenario, spaces, seed, stop);
  std::map<const Group*, std::vector<std::vector<int>>> points_of;
  for (auto& [key, g] : groups) {
    const auto& spec = scenario.templates[g.template_index];
    auto& pts = points_of[&g];
    for (const auto& st : g.stations) {
      std::vector<int> row;
      for (std::size_t p = 0; p < spec.participants.size(); ++p)
        row.push_back(st.valid ? times.add_pose(g.ways.types[p], geometry::compose(st.frame, spec.participants[p].goal))
                               : -1);
      pts.push_back(std::move(row));
    }
  }
  std::vector<Slot> slots;
  for (std::size_t i = 0; i < scenario.placements.size(); ++i) {
    const auto& p = scenario.placements[i];
    const auto* spec = scenario.find_template(p.template_name);
    Slot slot;
    slot.handoff_cost = spec->handoff_cost;
    for (const auto& part : spec->participants)
      slot.types.push_back(static_cast<int>(scenario.find_agent_type(part.type) - scenario.agent_types.data()));
    if (p.pose) {
      for (std::size_t k = 0; k < spec->participants.size(); ++k)
        slot.fixed_points.push_back(times.add_pose(slot.types[k], geometry::compose(*p.pose, spec->participants[k].goal)));
      slots.push_back(slot);
      continue;
    }
    slot.stations = &group_of[i]->stations;
    slot.station_points = points_of[group_of[i]];
    for (long c = 0; c < p.automatic->count; ++c) slots.push_back(slot);
  }
  std::vector<TaskEnds> tasks;
  auto add_task = [&](const geometry::Point2& a, const geometry::Point2& b) {
    TaskEnds ends;
    for (std::size_t t = 0; t < scenario.agent_types.size(); ++t) {
      ends.start.push_back(end_points(times, static_cast<int>(t), a));
      ends.goal.push_back(end_points(times, static_cast<int>(t), b));
    }
    tasks.push_back(std::move(ends));
  };
  if (options.sampled_tasks > 0) {
    geometry::Rng rng(geometry::derive_seed(seed, 7000));
    for (long n = 0; n < options.sampled_tasks; ++n) {
      geometry::Point2 ends[2];
      for (auto& e : ends) {
        const auto& space = spaces[rng.below(spaces.size())];
        const auto pose = space.sample_valid_pose(rng);
        e = pose ? geometry::Point2(pose->x, pose->y) : geometry::Point2(scenario.world.bounds.xmin, scenario.world.bounds.ymin);
      }
      add_task(ends[0], ends[1]);
    }
  } else {
    for (const auto& task : scenario.tasks) add_task(task.start, task.goal);
  }
  times.compute(stop);
  const PlacementObjective objective(times, std::move(slots), std::move(tasks));

  // Greedy start: each automatic slot in turn at its best station, the later ones left out.
  const std::size_t dim = objective.automatic_slots();
  Evaluations eval{objective, stop, options.max_evaluations, 0, kInvalidPlacement * 10, {}};
  std::vector<double> u(dim, -1.0);
  for (std::size_t k = 0; k < dim; ++k) {
    double best = kInvalidPlacement * 10, best_u = 0.0;
    for (const auto& st : *objective.automatic_slot(k).stations) {
      if (!st.valid) continue;
      u[k] = st.u;
      const double v = objective(u);
      if (v < best) best = v, best_u = st.u;
    }
    u[k] = best_u;
    stop.check();
  }
  report.greedy_objective = eval(u);

  std::vector<double> lower(dim, 0.0), upper(dim);
  for (std::size_t k = 0; k < dim; ++k) upper[k] = objective.automatic_slot(k).stations->back().u;
  report.algorithms = "greedy stations, then NLopt GN_CRS2_LM and LN_SBPLX";
  try {
    nlopt::srand(seed);
    nlopt::opt global(nlopt::GN_CRS2_LM, static_cast<unsigned>(dim));
    global.set_lower_bounds(lower);
    global.set_upper_bounds(upper);
    global.set_min_objective(&Evaluations::call, &eval);
    global.set_maxeval(static_cast<int>(options.max_evaluations * 3 / 4));
    std::vector<double> x = u;
    double f = 0.0;
    global.optimize(x, f);
    nlopt::opt local(nlopt::LN_SBPLX, static_cast<unsigned>(dim));
    local.set_lower_bounds(lower);
    local.set_upper_bounds(upper);
    local.set_min_objective(&Evaluations::call, &eval);
    local.set_xtol_abs(spacing / 20);
    local.set_maxeval(static_cast<int>(options.max_evaluations / 4));
    x = eval.best_u;
    local.optimize(x, f);
  } catch (const nlopt::forced_stop&) {
    // The budget or the time limit: keep the best seen.
  } catch (const std::exception&) {
    report.fallback = true;  // NLopt gave up (roundoff, bad input): keep the best seen, the greedy start at worst
  }
  stop.check();
  u = eval.best_u;
  report.objective = eval.best;
  report.evaluations = eval.count;

  // Poses; a position whose exact frame does not fit takes the nearest valid station.
  std::size_t k = 0;
  for (std::size_t i = 0; i < scenario.placements.size(); ++i) {
    const auto& p = scenario.placements[i];
    if (!p.automatic) {
      report.placements.push_back(p);
      continue;
    }
    const Group& g = *group_of[i];
    for (long c = 0; c < p.automatic->count; ++c, ++k) {
      geometry::Pose2 frame = g.shore->at(u[k]).frame();
      if (!template_fits(g.ways, frame, spaces, resolution)) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const auto& st : g.stations)
          if (st.valid && std::abs(st.u - u[k]) < nearest) nearest = std::abs(st.u - u[k]), frame = st.frame;
      }
      templates::Placement resolved;
      resolved.template_name = p.template_name;
      resolved.pose = frame;
      report.placements.push_back(resolved);
    }
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

search::Scenario with_placements(search::Scenario scenario, const PlacementReport& report) {
  scenario.placements = report.placements;
  return scenario;
}

}  // namespace itplan::placement
