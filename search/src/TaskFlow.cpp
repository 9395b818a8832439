#include <itplan/core/Numbers.hpp>
#include <itplan/search/TaskFlow.hpp>

#include <itplan/search/LatticeJoins.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace itplan::search {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Auction failures lead to a new search without the failed option; this many at most.
constexpr int kMaxStaffingRetries = 64;

std::string names(const std::vector<int>& types, const std::vector<geometry::AgentType>& all) {
  std::string out;
  for (const int t : types) out += (out.empty() ? "" : ", ") + all[t].name;
  return out.empty() ? "none" : out;
}

// What a clause says of the placements whose hand-off poses a lattice search
// was asked for: proven unjoined, unproven, or not searched.
std::string lattice_verdict(const std::vector<int>& placements, const LatticeReport* report,
                            const LatticeVerdicts* verdicts) {
  const auto all_in = [&](const std::set<int>& set) {
    return std::all_of(placements.begin(), placements.end(), [&](int p) { return set.count(p) > 0; });
  };
  std::ostringstream s = core::text_stream();
  if (verdicts && all_in(verdicts->none)) {
    s << ": a search of its state lattice (" << report->spacing << " m spacing, " << report->headings << " headings, "
      << report->states << " states expanded) found no way between them and its robots, so none exists whose poses "
      << "lie on that lattice";
  } else if (verdicts && !verdicts->exhausted.empty()) {
    s << ": a search of its state lattice (" << report->spacing << " m spacing, " << report->headings
      << " headings) gave up after " << report->states << " states without a way, which proves nothing";
  } else {
    s << ": the water or land between may not join them, or this sampled roadmap missed a way that needs room to "
         "turn (more samples may find it)";
  }
  return s.str();
}

std::string placement_list(const graph::Roadmap& roadmap, const std::vector<graph::VertexId>& vertices,
                           std::vector<int>& placements) {
  for (const graph::VertexId v : vertices) placements.push_back(roadmap.vertex(v).placement);
  std::sort(placements.begin(), placements.end());
  placements.erase(std::unique(placements.begin(), placements.end()), placements.end());
  std::ostringstream s = core::text_stream();
  s << "placement" << (placements.size() > 1 ? "s " : " ");
  for (std::size_t i = 0; i < placements.size(); ++i) s << (i ? ", " : "") << placements[i];
  return s.str();
}

// For each type with a turning radius: the placements whose hand-off poses
// of that type its robots cannot drive to (or, forward only, on from). A
// sampled roadmap of a car may miss a way that exists (joins that need
// room to turn), so the message says which poses were left unjoined, with
// how many samples, and what a search of the type's lattice proved, rather
// than only that no chain was found.
std::string unjoined_car_poses(graph::Roadmap& roadmap, const TaskFlowQuery& q, const Fleet& fleet) {
  const auto& types = *q.types;
  if (std::all_of(types.begin(), types.end(), [](const auto& t) { return t.holonomic(); })) return {};
  const std::vector<UnjoinedPoses> unjoined = unjoined_interaction_vertices(roadmap, types, fleet);
  std::ostringstream s = core::text_stream();
  for (std::size_t t = 0; t < types.size(); ++t) {
    const LatticeReport* report = q.lattice ? q.lattice->report(static_cast<int>(t)) : nullptr;
    std::ostringstream layer_text = core::text_stream();
    layer_text << "; the layer of " << types[t].name << " (turning no tighter than "
               << types[t].kinematics.turning_radius << " m, " << q.samples << " samples) takes none of its robots ";
    const std::string layer = layer_text.str();
    if (!unjoined[t].to.empty()) {
      std::vector<int> placements;
      s << layer << "to its hand-off poses at " << placement_list(roadmap, unjoined[t].to, placements)
        << lattice_verdict(placements, report, report ? &report->to : nullptr);
    }
    if (!unjoined[t].from.empty()) {
      std::vector<int> placements;
      s << layer << "from its hand-off poses at " << placement_list(roadmap, unjoined[t].from, placements)
        << " to another's" << lattice_verdict(placements, report, report ? &report->from : nullptr);
    }
  }
  return s.str();
}

// The link a chain most often lacks: a type with robots at the task's start
// or goal that no hand-off its robots can reach joins to another (no
// template names it, or no placement they reach has room for it). Reads the
// interaction edges StaffedComponents left open.
std::string types_that_never_hand_over(const graph::Roadmap& roadmap, const TaskFlowQuery& q, const Fleet& fleet) {
  const auto& types = *q.types;
  std::vector<char> hands_over(types.size(), 0);
  for (const graph::Edge e : roadmap.edges())
    if (roadmap.edge(e).kind == graph::EdgeKind::interaction && !roadmap.edge(e).forbidden)
      hands_over[static_cast<std::size_t>(roadmap.vertex(roadmap.source(e)).layer)] = 1;
  std::vector<int> alone;
  for (const auto& ends : {q.nodes->start_types, q.nodes->goal_types})
    for (const int t : ends)
      if (!hands_over[static_cast<std::size_t>(t)] &&
          std::find(fleet.type.begin(), fleet.type.end(), t) != fleet.type.end() &&
          std::find(alone.begin(), alone.end(), t) == alone.end())
        alone.push_back(t);
  static const std::vector<templates::TemplateSpec> kNone;
  const auto& specs = q.templates ? *q.templates : kNone;
  std::ostringstream s = core::text_stream();
  for (const int t : alone) {
    const std::string& name = types[static_cast<std::size_t>(t)].name;
    const bool named = std::any_of(specs.begin(), specs.end(), [&](const templates::TemplateSpec& spec) {
      return std::any_of(spec.participants.begin(), spec.participants.end(), [&](const templates::Participant& p) {
        const auto all = p.types();
        return std::find(all.begin(), all.end(), name) != all.end();
      });
    });
    const std::string a = std::string("aeiouAEIOU").find(name.front()) == std::string::npos ? "a " : "an ";
    s << "; "
      << (named ? "no placement that " + a + name + " can reach has room for it to hand over"
                : "no template lets " + a + name + " hand over")
      << " (templates: " << templates::templates_text(specs) << ")";
  }
  return s.str();
}

std::string why_infeasible(graph::Roadmap& roadmap, const TaskFlowQuery& q, const Fleet& fleet) {
  const scenario::Task& task = *q.task;
  const TaskNodes& nodes = *q.nodes;
  const auto& types = *q.types;
  std::ostringstream s = core::text_stream();
  s << "task '" << task.name << "': ";
  if (nodes.start_types.empty()) {
    s << "no agent type can stand within " << task.radius << " m of its start (" << task.start.x() << ", "
      << task.start.y() << ")";
    return s.str();
  }
  if (nodes.goal_types.empty()) {
    s << "no agent type can stand within " << task.radius << " m of its goal (" << task.goal.x() << ", "
      << task.goal.y() << ")";
    return s.str();
  }
  std::vector<int> unstaffed;
  for (std::size_t t = 0; t < types.size(); ++t)
    if (std::find(fleet.type.begin(), fleet.type.end(), static_cast<int>(t)) == fleet.type.end())
      unstaffed.push_back(static_cast<int>(t));
  s << "no chain of roadmaps and hand-offs that robots can reach joins its start to its goal (types at the start: "
    << names(nodes.start_types, types) << "; at the goal: " << names(nodes.goal_types, types)
    << "; types without robots: " << names(unstaffed, types) << ")" << types_that_never_hand_over(roadmap, q, fleet)
    << unjoined_car_poses(roadmap, q, fleet);
  return s.str();
}

}  // namespace

std::optional<double> payload_speed_bound(const graph::Roadmap& roadmap,
                                          const std::vector<geometry::AgentType>& types) {
  // For an admissible, consistent heuristic: the payload cannot move faster
  // than the fastest type drives, nor jump farther at a hand-off than its cost
  // allows; a free hand-off that jumps leaves no bound.
  double speed = 0.0;
  for (const auto& t : types) speed = std::max(speed, t.speed);
  std::optional<double> bound = speed;
  for (const graph::Edge e : roadmap.edges()) {
    const auto& d = roadmap.edge(e);
    if (d.kind != graph::EdgeKind::interaction) continue;
    const auto& a = roadmap.vertex(roadmap.source(e)).pose;
    const auto& b = roadmap.vertex(roadmap.target(e)).pose;
    const double jump = std::hypot(a.x - b.x, a.y - b.y);
    if (d.weight > 0.0 && bound)
      bound = std::max(*bound, jump / d.weight);
    else if (d.weight <= 0.0 && jump > 0.0)
      bound.reset();
  }
  return bound;
}

TaskFlow plan_task_flow(graph::Roadmap& roadmap, const TaskFlowQuery& query, Fleet& fleet,
                        graph::EdgeValidator& validator, TaskFlowStats& stats, const core::StopCondition& stop) {
  const scenario::Task& task = *query.task;
  const TaskNodes& nodes = *query.nodes;
  graph::Heuristic heuristic;
  if (query.payload_speed) {
    heuristic = [&roadmap, &task, speed = *query.payload_speed](graph::VertexId v) {
      const auto& data = roadmap.vertex(v);
      if (data.layer < 0) return 0.0;
      const double dx = data.pose.x - task.goal.x(), dy = data.pose.y - task.goal.y();
      return std::max(0.0, std::sqrt(dx * dx + dy * dy) - task.radius) / speed;
    };
  }

  TaskFlow flow;
  // Options taken out for this task's staffing only; later tasks may staff them.
  std::vector<graph::Edge> taken_out;
  struct Restore {
    graph::Roadmap& roadmap;
    std::vector<graph::Edge>& edges;
    ~Restore() {
      for (const auto& e : edges) roadmap.allow(e);
    }
  } restore{roadmap, taken_out};
  for (int attempt = 0; attempt <= kMaxStaffingRetries; ++attempt) {
    auto t0 = Clock::now();
    const graph::Path path =
        graph::lazy_shortest_path(roadmap, nodes.start, nodes.goal, validator, query.algorithm, heuristic, {}, stop);
    ++stats.roadmap_searches;
    stats.graph_searches += path.searches;
    stats.search_s += since(t0);
    if (!path.found) {
      flow.message = why_infeasible(roadmap, query, fleet);
      return flow;
    }
    std::vector<Subtask> subtasks = decompose(roadmap, path);
    if (query.first_carrier >= 0) subtasks.front().carrier = query.first_carrier;
    if (query.spaces) {
      // Before the auction, so that it weighs the paths the robots will drive.
      t0 = Clock::now();
      if (query.smoothing)
        smooth_subtasks(roadmap, subtasks, *query.spaces, query.resolution, query.smoothing_seed, stats.smoothing,
                        stop);
      else
        write_subtask_paths(roadmap, subtasks, *query.spaces, query.resolution);
      stats.smoothing_s += since(t0);
    }
    t0 = Clock::now();
    const AuctionOutcome outcome =
        run_auction(roadmap, subtasks, fleet, validator, query.algorithm, stop, task.release);
    stats.graph_searches += outcome.searches;
    stats.auction_s += since(t0);
    if (outcome.staffed) {
      flow.solved = true;
      flow.roadmap_cost = path.cost;
      flow.cost = 0.0;
      for (const auto& sub : subtasks) flow.cost += sub.duration + (sub.handoff ? sub.handoff->cost : 0.0);
      flow.finish = outcome.finish;
      flow.subtasks = std::move(subtasks);
      return flow;
    }
    // No robot can reach that subtask: search again without that option.
    roadmap.forbid(subtasks[outcome.unstaffed].entry);
    taken_out.push_back(subtasks[outcome.unstaffed].entry);
  }
  flow.message = "task '" + task.name + "': no robots could be found for the subtasks of " +
                 std::to_string(kMaxStaffingRetries) + " task flows in a row";
  return flow;
}

}  // namespace itplan::search
