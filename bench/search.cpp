// The graph search on combined roadmaps of 10^5 and 10^6 vertices (the
// generated large world, both layers, six docks, one task): itplan's A*
// against its early-exit Dijkstra and against plain Boost.Graph astar_search
// over an adjacency_list of the same usable edges, in itplan's vertex order
// (Morton) and in a shuffled order (what draw order gives); also itplan's own
// search on the shuffled roadmap, to separate storage from order. And the
// memory the planner holds.
//
// Queries: the task's (virtual start to virtual goal across the river, the
// whole combined roadmap) and 20 drives between random truck vertices of one
// component. Every edge on their paths is validated first, so every search
// timed runs once and returns a valid path.
//
// Usage: itplan_bench_search [--quick | --samples N]   Last lines: "case NAME: ... ratio R".
#include "Help.hpp"
#include "Memory.hpp"

#include "support/LargeWorld.hpp"
#include "support/PerformanceWorlds.hpp"

#include <itplan/graph/Components.hpp>
#include <itplan/graph/Prm.hpp>
#include <itplan/planner/Planner.hpp>
#include <itplan/run/Run.hpp>
#include <itplan/scenario/ScenarioCheck.hpp>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/astar_search.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <string>
#include <vector>

using namespace itplan;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Query {
  graph::VertexId from, to;
  bool motion_only;
  double speed;
};

using BglGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                                       boost::property<boost::edge_weight_t, double>>;

// The usable edges of `r`, vertex v renumbered order[v].
BglGraph to_bgl(const graph::Roadmap& r, const std::vector<graph::VertexId>& order, bool motion_only) {
  BglGraph g(r.num_vertices());
  for (const graph::Edge e : r.edges()) {
    if (!r.usable(e) || (motion_only && r.edge(e).kind != graph::EdgeKind::motion)) continue;
    boost::add_edge(order[r.source(e)], order[r.target(e)], r.edge(e).weight, g);
  }
  return g;
}

// The same roadmap with vertex v renumbered order[v].
graph::Roadmap renumbered(const graph::Roadmap& r, const std::vector<graph::VertexId>& order) {
  std::vector<graph::VertexId> inverse(order.size());
  for (graph::VertexId v = 0; v < order.size(); ++v) inverse[order[v]] = v;
  graph::Roadmap out;
  out.reserve(r.num_vertices(), r.num_edges(), r.num_motions());
  for (graph::VertexId v = 0; v < r.num_vertices(); ++v) out.add_vertex(r.vertex(inverse[v]));
  std::vector<std::uint32_t> motion_of(r.num_motions(), graph::kNone);
  for (const graph::Edge e : r.edges()) {
    const graph::EdgeData& d = r.edge(e);
    if (d.kind != graph::EdgeKind::motion) {
      out.add_edge(order[r.source(e)], order[r.target(e)], d);
    } else if (e == r.motion_edge(d.motion)) {
      const auto m = out.add_motion(order[r.source(e)], order[r.target(e)], d.weight);
      out.set_verdict(m, r.verdict(e));
    }
  }
  return out;
}

struct FoundTarget {};
struct StopAt : boost::default_astar_visitor {
  std::size_t target;
  template <class G>
  void examine_vertex(std::size_t v, const G&) {
    if (v == target) throw FoundTarget{};
  }
};

struct Bound : boost::astar_heuristic<BglGraph, double> {
  const std::vector<geometry::Pose2>* poses;  // by BGL vertex
  const std::vector<int>* layer;
  geometry::Pose2 goal;
  double speed;
  double operator()(std::size_t v) const {
    if ((*layer)[v] < 0) return 0.0;
    const auto& p = (*poses)[v];
    return std::sqrt((p.x - goal.x) * (p.x - goal.x) + (p.y - goal.y) * (p.y - goal.y)) / speed;
  }
};

double bgl_astar(const BglGraph& g, const std::vector<geometry::Pose2>& poses, const std::vector<int>& layer,
                 std::size_t from, std::size_t to, double speed) {
  const std::size_t n = boost::num_vertices(g);
  std::vector<double> distance(n), rank(n);
  std::vector<std::size_t> predecessor(n);
  StopAt vis;
  vis.target = to;
  Bound h;
  h.poses = &poses, h.layer = &layer, h.goal = poses[to], h.speed = speed;
  try {
    boost::astar_search(
        g, from, h,
        boost::visitor(vis)
            .distance_map(boost::make_iterator_property_map(distance.begin(), get(boost::vertex_index, g)))
            .rank_map(boost::make_iterator_property_map(rank.begin(), get(boost::vertex_index, g)))
            .predecessor_map(boost::make_iterator_property_map(predecessor.begin(), get(boost::vertex_index, g))));
  } catch (const FoundTarget&) {
    return distance[to];
  }
  return -1;
}

graph::Heuristic bound_to(const graph::Roadmap& r, graph::VertexId to, double speed) {
  const geometry::Pose2 goal = r.vertex(to).pose;
  return [&r, goal, speed](graph::VertexId v) {
    const auto& d = r.vertex(v);
    if (d.layer < 0) return 0.0;
    return std::sqrt((d.pose.x - goal.x) * (d.pose.x - goal.x) + (d.pose.y - goal.y) * (d.pose.y - goal.y)) / speed;
  };
}

// Best of `rounds` of running every query; the sum of their costs, to compare.
template <class F>
double best_time(int rounds, F&& f, double& cost_sum) {
  double best = 1e300;
  for (int i = 0; i < rounds; ++i) {
    const auto t0 = Clock::now();
    cost_sum = f();
    best = std::min(best, seconds_since(t0));
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  if (itplan::bench::help_asked(argc, argv)) return 0;
  std::vector<long> sizes{50000, 500000};  // samples per layer: two layers make 10^5 and 10^6 vertices
  if (argc > 1 && !std::strcmp(argv[1], "--quick"))
    sizes = {20000};
  else if (argc > 2 && !std::strcmp(argv[1], "--samples"))
    sizes = {std::atol(argv[2])};
  std::vector<std::pair<std::string, double>> cases;
  for (const long samples : sizes) {
    const double rss0 = bench::resident_mib();
    const scenario::Scenario s = bench::large_world(samples);
    auto check = scenario::check_scenario(s);
    if (!check.ok()) return 1;
    planner::Planner planner(s, check.free_spaces, run::seed_for(s, std::nullopt));
    const auto t0 = Clock::now();
    planner.build();
    const double setup_s = seconds_since(t0);
    const auto plan = planner.plan();
    const double rss1 = bench::resident_mib();
    const graph::Roadmap& built = planner.roadmap();
    const std::size_t n = built.num_vertices(), m = built.num_edges();
    std::printf("\ncombined roadmap: %zu vertices, %zu directed edges, %zu motions; setup %.2f s; task %s\n", n, m,
                built.num_motions(), setup_s, planner::to_string(plan.status));
    const double per_vertex = sizeof(graph::VertexData) + sizeof(std::vector<graph::OutEdge>);
    std::printf(
        "memory: roadmap %.1f MiB: %.0f bytes a vertex (its data and out-list), %.1f a directed edge (data, "
        "ends, out-entry, flags, its share of the motion); the planner's process grew by %.1f MiB "
        "resident (setup and solve: free spaces, templates, roadmap, k-d trees)\n",
        built.memory_bytes() / 1048576.0, per_vertex, (double(built.memory_bytes()) - n * per_vertex) / m, rss1 - rss0);
    const std::string size = samples >= 500000 ? "1e6" : "1e5";
    cases.emplace_back("memory_mib_" + size, rss1 - rss0);

    graph::Roadmap r = built;  // the searches validate edges; keep the planner's as it is
    std::vector<Query> queries;
    graph::VertexId start = graph::kNone, goal = graph::kNone;
    for (graph::VertexId v = 0; v < n; ++v) {
      if (r.vertex(v).role == graph::VertexRole::task_start) start = v;
      if (r.vertex(v).role == graph::VertexRole::task_goal) goal = v;
    }
    queries.push_back({start, goal, false, 2.0});
    const auto component = graph::motion_components(r);
    core::Rng rng(3);
    while (queries.size() < 21) {
      const auto a = static_cast<graph::VertexId>(rng.below(n)), b = static_cast<graph::VertexId>(rng.below(n));
      if (r.vertex(a).layer == 0 && r.vertex(b).layer == 0 && component[a] == component[b] && a != b)
        queries.push_back({a, b, true, 1.5});
    }
    const std::vector<geometry::FreeSpace>& spaces = check.free_spaces;
    graph::EdgeValidator validator(spaces, s.planner.prm.resolution);
    for (const auto& q : queries)  // validate every path: later searches find it at once
      graph::lazy_shortest_path(r, q.from, q.to, validator, graph::SearchAlgorithm::astar, bound_to(r, q.to, q.speed),
                                {q.motion_only});

    double tightness = 0;  // the bound at the start over the path's cost, mean over the drives
    for (std::size_t i = 1; i < queries.size(); ++i) {
      const auto p =
          graph::lazy_shortest_path(r, queries[i].from, queries[i].to, validator, graph::SearchAlgorithm::astar,
                                    bound_to(r, queries[i].to, queries[i].speed), {true});
      tightness += bound_to(r, queries[i].to, queries[i].speed)(queries[i].from) / p.cost / double(queries.size() - 1);
    }
    std::printf("the A* bound at a drive's start is %.2f of its cost (mean)\n", tightness);
    auto run_ours = [&](graph::Roadmap& g, const std::vector<graph::VertexId>& order, bool task,
                        graph::SearchAlgorithm a) {
      double sum = 0;
      for (std::size_t i = task ? 0 : 1; i < (task ? 1 : queries.size()); ++i) {
        const auto& q = queries[i];
        const auto p = graph::lazy_shortest_path(g, order[q.from], order[q.to], validator, a,
                                                 bound_to(g, order[q.to], q.speed), {q.motion_only});
        if (p.searches != 1) std::printf("  (a search found an unchecked path)\n");
        sum += p.cost;
      }
      return sum;
    };
    std::vector<graph::VertexId> identity(n), shuffled(n);
    std::iota(identity.begin(), identity.end(), 0);
    shuffled = identity;
    for (std::size_t i = n - 1; i > 0; --i) std::swap(shuffled[i], shuffled[rng.below(i + 1)]);
    graph::Roadmap shuffled_roadmap = renumbered(r, shuffled);

    for (const bool task : {true, false}) {
      const std::string what = task ? "task" : "drives";
      const int rounds = task ? 5 : 3;
      double c_astar, c_dijkstra, c_shuffled, c_bgl, c_bgl_shuffled;
      const double astar = best_time(
          rounds, [&] { return run_ours(r, identity, task, graph::SearchAlgorithm::astar); }, c_astar);
      const double dijkstra = best_time(
          rounds, [&] { return run_ours(r, identity, task, graph::SearchAlgorithm::dijkstra); }, c_dijkstra);
      const double ours_shuffled = best_time(
          rounds, [&] { return run_ours(shuffled_roadmap, shuffled, task, graph::SearchAlgorithm::astar); },
          c_shuffled);
      double bgl_time[2];
      double* costs[2] = {&c_bgl, &c_bgl_shuffled};
      for (int k = 0; k < 2; ++k) {
        const auto& order = k == 0 ? identity : shuffled;
        const BglGraph g = to_bgl(r, order, !task);
        std::vector<geometry::Pose2> poses(n);
        std::vector<int> layer(n);
        for (graph::VertexId v = 0; v < n; ++v) poses[order[v]] = r.vertex(v).pose, layer[order[v]] = r.vertex(v).layer;
        bgl_time[k] = best_time(
            rounds,
            [&] {
              double sum = 0;
              for (std::size_t i = task ? 0 : 1; i < (task ? 1 : queries.size()); ++i)
                sum += bgl_astar(g, poses, layer, order[queries[i].from], order[queries[i].to], queries[i].speed);
              return sum;
            },
            *costs[k]);
      }
      std::printf(
          "%s, %s: A* %.2f ms, Dijkstra %.2f ms, A* shuffled %.2f ms, BGL A* %.2f ms, BGL A* shuffled %.2f ms; "
          "costs %.3f %.3f %.3f %.3f %.3f\n",
          size.c_str(), what.c_str(), 1e3 * astar, 1e3 * dijkstra, 1e3 * ours_shuffled, 1e3 * bgl_time[0],
          1e3 * bgl_time[1], c_astar, c_dijkstra, c_shuffled, c_bgl, c_bgl_shuffled);
      cases.emplace_back("astar_vs_dijkstra_" + what + "_" + size + ": A*/Dijkstra time", astar / dijkstra);
      cases.emplace_back("astar_vs_bgl_" + what + "_" + size + ": itplan/BGL (draw order) time", astar / bgl_time[1]);
      cases.emplace_back("astar_vs_bgl_same_order_" + what + "_" + size + ": itplan/BGL (Morton order) time",
                         astar / bgl_time[0]);
      cases.emplace_back("morton_" + what + "_" + size + ": Morton/shuffled time", astar / ours_shuffled);
    }
  }
  // A roadmap whose costs the bound nearly matches: a point robot (turning
  // free) on the open performance world, 10^6 samples; the same 20-drive
  // comparison. What A* gains is bounded by how tight its bound is.
  if (sizes.size() > 1 || sizes.front() >= 500000) {
    const geometry::World w = bench::performance_world(10);
    const geometry::AgentType type = bench::point_robot();
    std::vector<geometry::FreeSpace> spaces;
    spaces.emplace_back(w, type);
    const geometry::FreeSpace& space = spaces.front();
    graph::Roadmap r;
    core::Rng rng(1);
    const auto members = graph::add_samples(r, 0, space, 1000000, rng);
    const graph::LayerIndex index(r, members, graph::heading_weight(type));
    graph::join_k_nearest(r, index, 10, type);
    graph::EdgeValidator validator(spaces, 0.1);
    std::vector<Query> queries;
    const auto component = graph::motion_components(r);
    while (queries.size() < 20) {
      const auto a = static_cast<graph::VertexId>(rng.below(r.num_vertices()));
      const auto b = static_cast<graph::VertexId>(rng.below(r.num_vertices()));
      if (component[a] == component[b] && a != b) queries.push_back({a, b, true, type.speed});
    }
    double tightness = 0;
    for (const auto& q : queries) {
      const auto p = graph::lazy_shortest_path(r, q.from, q.to, validator, graph::SearchAlgorithm::astar,
                                               bound_to(r, q.to, q.speed), {true});
      tightness += bound_to(r, q.to, q.speed)(q.from) / p.cost / double(queries.size());
    }
    auto all = [&](graph::SearchAlgorithm a) {
      double sum = 0;
      for (const auto& q : queries)
        sum += graph::lazy_shortest_path(r, q.from, q.to, validator, a, bound_to(r, q.to, q.speed), {true}).cost;
      return sum;
    };
    double ca, cd;
    const double astar = best_time(
        3, [&] { return all(graph::SearchAlgorithm::astar); }, ca);
    const double dijkstra = best_time(
        3, [&] { return all(graph::SearchAlgorithm::dijkstra); }, cd);
    std::printf("\npoint robot, %zu vertices: bound %.2f of the cost; A* %.2f ms, Dijkstra %.2f ms; costs %.3f %.3f\n",
                r.num_vertices(), tightness, 1e3 * astar, 1e3 * dijkstra, ca, cd);
    cases.emplace_back("astar_vs_dijkstra_point_drives_1e6: A*/Dijkstra time", astar / dijkstra);
  }
  for (const auto& [name, value] : cases) {
    if (name.rfind("memory", 0) == 0)
      std::printf("case %s: resident MiB %.1f\n", name.c_str(), value);
    else
      std::printf("case %s ratio %.3f\n", name.c_str(), value);
  }
  return 0;
}
