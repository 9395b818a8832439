#include <itplan/placement/AutoPlacement.hpp>

#include <itplan/core/Rng.hpp>
#include <itplan/placement/Objective.hpp>
#include <itplan/placement/Stations.hpp>
#include <itplan/placement/TravelTimes.hpp>
#include <itplan/planner/Planner.hpp>
#include <itplan/planner/ScenarioTemplates.hpp>
#include <itplan/templates/CombinedRoadmap.hpp>
#include "PlacementSearch.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

namespace itplan::placement {
namespace {

constexpr int kHeadings = 8;             // poses tried at each task point, as the task nodes do
constexpr double kMaxStations = 800;     // per template and boundary, corners aside
constexpr std::size_t kNearCorners = 3;  // corner stations polish tries around each placement
constexpr double kClose = 0.03;          // planned costs this close are judged over more seeds
constexpr int kJudgeSeeds = 3;           // roadmap seeds that judge close candidates
constexpr int kPolishPasses = 2;
constexpr std::size_t kJudged = 2;  // moves per placement and pass judged over every seed
constexpr long kPolishPlans = 24;   // a bound on polishing's plans, so that big worlds stay quick (and runs repeatable)
// (metres along the template's x axis, radians) tried around each automatic placement.
constexpr std::pair<double, double> kNudges[] = {
    {0.0, 0.35}, {0.0, -0.35}, {0.0, 0.7}, {0.0, -0.7}, {0.6, 0.0}, {-0.6, 0.0}, {1.2, 0.0}, {-1.2, 0.0},
};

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

// One placement run: the scenario's groups of stations, the travel-time
// table over them, and the objective the searches minimise.
class Placing {
 public:
  Placing(const scenario::Scenario& scenario, const std::vector<geometry::FreeSpace>& spaces, std::uint64_t seed,
          const PlacementOptions& options, const core::StopCondition& stop)
      : s_(scenario),
        spaces_(spaces),
        seed_(seed),
        options_(options),
        stop_(stop),
        resolution_(scenario.planner.prm.resolution),
        spacing_(options.spacing > 0 ? options.spacing : 0.5) {}

  void run(PlacementReport& report) {
    find_stations(report);
    const PlacementObjective objective = tabulate();
    Evaluations eval{objective, stop_, options_.max_evaluations, 0, kInvalidPlacement * 10, {}, 1, {}};
    eval.keep = static_cast<std::size_t>(std::max(1L, options_.confirm));
    switch (options_.search) {
      case PlacementSearch::optimise:
        optimise(objective, eval, spacing_, seed_, report);
        refine_on_stations(objective, eval);
        break;
      case PlacementSearch::dense:
        dense(objective, eval);
        break;
      case PlacementSearch::random:
        random_stations(objective, eval, seed_);
        break;
    }
    stop_.check();
    report.objective = eval.best;
    report.evaluations = eval.count;
    report.placements = resolve(eval.best_u);
    const bool plan_for_real = options_.confirm > 1 && !s_.tasks.empty() && options_.sampled_tasks == 0;
    if (plan_for_real && !eval.top.empty()) confirm_by_planning(eval.top, report);
    if (plan_for_real && options_.polish && report.planned > 0.0) polish(report);
  }

 private:
  // Each template's ways, built as the planner builds it (same seed stream).
  const TemplateWays& ways_of(int t) {
    auto [it, fresh] = ways_.try_emplace(t);
    if (fresh)
      it->second = template_ways(planner::build_scenario_template(s_, static_cast<std::size_t>(t), seed_, stop_));
    return it->second;
  }

  static std::vector<geometry::Pose2> world_way(const geometry::Pose2& frame, const std::vector<geometry::Pose2>& way) {
    std::vector<geometry::Pose2> out;
    for (const auto& p : way) out.push_back(geometry::compose(frame, p));
    return out;
  }

  // Stations for every (template, boundary) an automatic placement asks for.
  void find_stations(PlacementReport& report) {
    group_of_.assign(s_.placements.size(), nullptr);
    for (std::size_t i = 0; i < s_.placements.size(); ++i) {
      const auto& p = s_.placements[i];
      if (!p.automatic) continue;
      const int t = s_.template_index(p.template_name);
      const auto key = std::make_tuple(t, p.automatic->between[0], p.automatic->between[1]);
      auto [it, fresh] = groups_.try_emplace(key);
      if (fresh) {
        stop_.check();
        fill_group(it->second, t, i, report);
      }
      group_of_[i] = &it->second;
    }
  }

  void fill_group(Group& g, int t, std::size_t i, PlacementReport& report) {
    const auto& p = s_.placements[i];
    g.template_index = t;
    g.ways = ways_of(t);
    g.shore = std::make_unique<ShoreCoordinate>(
        extract_shorelines(s_.world, p.automatic->between[0], p.automatic->between[1]));
    const std::string& from = p.automatic->between[0];
    const std::string& into = p.automatic->between[1];
    const std::string boundary = "the boundary from " + from + " into " + into;
    if (g.shore->lines().empty())
      throw PlacementError(static_cast<int>(i), "template '" + s_.templates[t].name +
                                                    "' has nowhere to go: the world has no boundary from " + from +
                                                    " into " + into + " (no region of " + from +
                                                    ", obstacles cut out, meets one of " + into + ")");
    // Long shores get sparser stations: the travel-time table grows with their square.
    g.stations =
        stations_along(*g.shore, std::max(spacing_, g.shore->length() / kMaxStations), g.ways, spaces_, resolution_);
    report.stations += static_cast<long>(g.stations.size());
    report.shoreline_length += g.shore->length();
    for (const auto& st : g.stations) report.valid_stations += st.valid;
    if (std::none_of(g.stations.begin(), g.stations.end(), [](const Station& st) { return st.valid; }))
      throw PlacementError(static_cast<int>(i), "template '" + s_.templates[t].name + "' fits nowhere along " +
                                                    boundary + " (" + std::to_string(g.stations.size()) +
                                                    " places tried, " +
                                                    std::to_string(static_cast<long>(g.shore->length())) + " m)");
  }

  // Travel times between every station's interaction poses, the fixed
  // placements' and the tasks' ends; the objective over them.
  PlacementObjective tabulate() {
    times_ = std::make_unique<TravelTimes>(s_, spaces_, seed_, stop_);
    std::map<const Group*, std::vector<std::vector<int>>> points_of;
    for (auto& [key, g] : groups_) {
      const auto& spec = s_.templates[g.template_index];
      auto& pts = points_of[&g];
      for (const auto& st : g.stations) {
        std::vector<int> row;
        for (std::size_t p = 0; p < spec.participants.size(); ++p)
          row.push_back(st.valid ? times_->add_way(g.ways.types[p], world_way(st.frame, g.ways.ways[p])) : -1);
        pts.push_back(std::move(row));
      }
    }
    std::vector<Slot> slots;
    for (std::size_t i = 0; i < s_.placements.size(); ++i) {
      const auto& p = s_.placements[i];
      const auto* spec = s_.find_template(p.template_name);
      Slot slot;
      slot.handoff_cost = spec->handoff_cost;
      for (const auto& part : spec->participants) slot.types.push_back(s_.agent_type_index(part.type));
      if (p.pose) {
        const TemplateWays& ways = ways_of(s_.template_index(p.template_name));
        for (std::size_t k = 0; k < spec->participants.size(); ++k)
          slot.fixed_points.push_back(times_->add_way(slot.types[k], world_way(*p.pose, ways.ways[k])));
        slots.push_back(slot);
        continue;
      }
      slot.stations = &group_of_[i]->stations;
      slot.station_points = points_of[group_of_[i]];
      for (long c = 0; c < p.automatic->count; ++c) slots.push_back(slot);
    }
    std::vector<TaskEnds> tasks = task_ends();
    times_->compute(stop_);
    return PlacementObjective(*times_, std::move(slots), std::move(tasks));
  }

  // The scenario's tasks, or sampled task pairs, as points on each type's roadmap.
  std::vector<TaskEnds> task_ends() {
    std::vector<TaskEnds> tasks;
    auto add_task = [&](const geometry::Point2& a, const geometry::Point2& b) {
      TaskEnds ends;
      for (std::size_t t = 0; t < s_.agent_types.size(); ++t) {
        ends.start.push_back(end_points(*times_, static_cast<int>(t), a));
        ends.goal.push_back(end_points(*times_, static_cast<int>(t), b));
      }
      tasks.push_back(std::move(ends));
    };
    if (options_.sampled_tasks > 0) {
      core::Rng rng(core::derive_seed(seed_, core::SeedStream::sampled_tasks));
      for (long n = 0; n < options_.sampled_tasks; ++n) {
        geometry::Point2 ends[2];
        for (auto& e : ends) {
          const auto& space = spaces_[rng.below(spaces_.size())];
          const auto pose = space.sample_valid_pose(rng);
          e = pose ? geometry::Point2(pose->x, pose->y) : geometry::Point2(s_.world.bounds.xmin, s_.world.bounds.ymin);
        }
        add_task(ends[0], ends[1]);
      }
    } else {
      for (const auto& task : s_.tasks) add_task(task.start, task.goal);
    }
    return tasks;
  }

  // Poses; a position whose exact frame does not fit takes the nearest valid station.
  std::vector<templates::Placement> resolve(const std::vector<double>& u) const {
    std::vector<templates::Placement> out;
    std::size_t k = 0;
    for (std::size_t i = 0; i < s_.placements.size(); ++i) {
      const auto& p = s_.placements[i];
      if (!p.automatic) {
        out.push_back(p);
        continue;
      }
      const Group& g = *group_of_[i];
      for (long c = 0; c < p.automatic->count; ++c, ++k) {
        geometry::Pose2 frame = g.shore->at(u[k]).frame();
        if (!template_fits(g.ways, frame, spaces_, resolution_, true)) {
          double nearest = std::numeric_limits<double>::infinity();
          for (const auto& st : g.stations)
            if (st.valid && std::abs(st.u - u[k]) < nearest) nearest = std::abs(st.u - u[k]), frame = st.frame;
        }
        templates::Placement resolved;
        resolved.template_name = p.template_name;
        resolved.pose = frame;
        out.push_back(resolved);
      }
    }
    return out;
  }

  // The mean planned cost of the scenario's tasks with these placements, over
  // `seeds` roadmap seeds (the run's own first, whose cost `first` may already
  // give); nothing when the stop condition ran out.
  std::optional<double> planned_cost(const std::vector<templates::Placement>& placements, int seeds,
                                     PlacementReport& report, std::optional<double> first = std::nullopt) {
    double total = first.value_or(0.0);
    for (int k = first ? 1 : 0; k < seeds; ++k) {
      scenario::Scenario candidate = s_;
      candidate.placements = placements;
      candidate.planner.improvement_iterations = 0;  // judged by the flows' costs, which it does not lower
      const std::uint64_t seed =
          k == 0 ? seed_ : core::derive_seed(seed_, core::SeedStream::judging, static_cast<std::uint64_t>(k));
      planner::Planner planner(std::move(candidate), spaces_, seed);
      if (planner.build(stop_) != planner::Status::solved) return std::nullopt;
      const planner::PlanResult r = planner.plan({.stop = stop_});
      double sum = 0.0;
      for (const auto& t : r.tasks) sum += t.status == planner::Status::solved ? t.cost : kNoFlow;
      total += sum / static_cast<double>(r.tasks.size());
      ++report.confirmed;
    }
    return total / seeds;
  }

  // The estimate ranks, the planner decides among the best few; candidates
  // within kClose of the best on the run's seed are judged over kJudgeSeeds
  // roadmap seeds, so that one roadmap's luck does not choose the docks.
  void confirm_by_planning(const std::vector<std::pair<double, std::vector<double>>>& top, PlacementReport& report) {
    struct Planned {
      double estimate, cost;
      std::vector<templates::Placement> placements;
    };
    std::vector<Planned> planned;
    for (const auto& [estimate, u] : top) {
      std::vector<templates::Placement> placements = resolve(u);
      const auto cost = planned_cost(placements, 1, report);
      if (!cost) break;
      planned.push_back({estimate, *cost, std::move(placements)});
    }
    if (planned.empty()) return;
    const double best_once = std::min_element(planned.begin(), planned.end(), [](const auto& a, const auto& b) {
                               return a.cost < b.cost;
                             })->cost;
    const Planned* chosen = nullptr;
    double chosen_cost = std::numeric_limits<double>::infinity();
    for (const auto& c : planned) {
      if (c.cost > best_once * (1 + kClose)) continue;
      const auto judged = planned_cost(c.placements, kJudgeSeeds, report, c.cost);
      if (judged && *judged < chosen_cost) chosen_cost = *judged, chosen = &c;
    }
    if (!chosen) return;
    report.placements = chosen->placements;
    report.objective = chosen->estimate;
    report.planned = chosen_cost;
  }

  // The frames polish tries around a placement: turned, moved along its axis,
  // and the few nearest corner stations (tips the estimate ranked a little lower).
  static std::vector<geometry::Pose2> moves_around(const geometry::Pose2& at, const Group& group) {
    std::vector<geometry::Pose2> out;
    for (const auto& [dx, dtheta] : kNudges) out.push_back(geometry::compose(at, geometry::Pose2{dx, 0.0, dtheta}));
    std::vector<std::pair<double, const Station*>> corners;
    for (const auto& st : group.stations) {
      const double d = std::hypot(st.frame.x - at.x, st.frame.y - at.y);
      if (st.valid && st.corner && d > 0.1 && d <= kNearStations) corners.emplace_back(d, &st);
    }
    std::sort(corners.begin(), corners.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t k = 0; k < corners.size() && k < kNearCorners; ++k) out.push_back(corners[k].second->frame);
    return out;
  }

  // Where the estimate's stations end, the planner takes over: each automatic
  // placement is turned and moved along its own axis (into the water, onto
  // the land) where the template still fits, and a change is kept when it
  // plans cheaper over kJudgeSeeds seeds. Shore normals are only where the
  // search starts: on a tip the best dock faces along the lake.
  void polish(PlacementReport& report) {
    std::vector<std::pair<std::size_t, const Group*>> automatic;  // index in report.placements, its stations
    {
      std::size_t k = 0;
      for (std::size_t i = 0; i < s_.placements.size(); ++i) {
        const auto& p = s_.placements[i];
        const long n = p.automatic ? p.automatic->count : 1;
        for (long c = 0; c < n; ++c, ++k)
          if (p.automatic) automatic.emplace_back(k, group_of_[i]);
      }
    }
    std::vector<int> template_of(report.placements.size());
    for (std::size_t i = 0; i < report.placements.size(); ++i)
      template_of[i] = s_.template_index(report.placements[i].template_name);
    double cost = report.planned;
    const long budget = report.confirmed + kPolishPlans;
    for (int pass = 0; pass < kPolishPasses && report.confirmed < budget; ++pass) {
      bool improved = false;
      for (const auto& [i, group] : automatic) {
        if (report.confirmed >= budget) break;
        const TemplateWays& ways = ways_of(template_of[i]);
        const geometry::Pose2 at = *report.placements[i].pose;
        // Every move planned once; the best few judged over all seeds; the best of those kept.
        std::vector<std::pair<double, geometry::Pose2>> looked;
        for (const geometry::Pose2& moved : moves_around(at, *group)) {
          if (!template_fits(ways, moved, spaces_, resolution_, true)) continue;
          std::vector<templates::Placement> candidate = report.placements;
          candidate[i].pose = moved;
          const auto once = planned_cost(candidate, 1, report);
          if (!once) return;
          if (*once < cost * (1 + kClose)) looked.emplace_back(*once, moved);
        }
        std::stable_sort(looked.begin(), looked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        std::optional<geometry::Pose2> best;
        double best_cost = cost - 1e-9;
        for (std::size_t k = 0; k < looked.size() && k < kJudged; ++k) {
          std::vector<templates::Placement> candidate = report.placements;
          candidate[i].pose = looked[k].second;
          const auto judged = planned_cost(candidate, kJudgeSeeds, report, looked[k].first);
          if (!judged) return;
          if (*judged < best_cost) best_cost = *judged, best = looked[k].second;
        }
        if (best) {
          cost = best_cost;
          report.planned = cost;  // kept with the placements, should a later plan run out of time
          report.placements[i].pose = *best;
          improved = true;
          ++report.polished;
        }
      }
      if (!improved) break;
    }
  }

  const scenario::Scenario& s_;
  const std::vector<geometry::FreeSpace>& spaces_;
  std::uint64_t seed_;
  const PlacementOptions& options_;
  const core::StopCondition& stop_;
  double resolution_, spacing_;
  std::map<int, TemplateWays> ways_;
  std::map<std::tuple<int, std::string, std::string>, Group> groups_;
  std::vector<Group*> group_of_;
  std::unique_ptr<TravelTimes> times_;
};

}  // namespace

PlacementReport place_templates(const scenario::Scenario& scenario, const std::vector<geometry::FreeSpace>& spaces,
                                std::uint64_t seed, const PlacementOptions& options, const core::StopCondition& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  PlacementReport report;
  try {
    Placing(scenario, spaces, seed, options, stop).run(report);
  } catch (const core::Stopped& e) {
    report.status = planner::status_of(e.reason);
    report.placements.clear();
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

scenario::Scenario with_placements(scenario::Scenario scenario, const PlacementReport& report) {
  scenario.placements = report.placements;
  return scenario;
}

bool has_automatic_placements(const scenario::Scenario& scenario) {
  return std::any_of(scenario.placements.begin(), scenario.placements.end(),
                     [](const templates::Placement& p) { return p.automatic.has_value(); });
}

}  // namespace itplan::placement
