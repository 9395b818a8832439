// itplan's PRM against OMPL's geometric::PRM on the same world: the same
// validity function (itplan's FreeSpace::is_valid, called by OMPL through a
// StateValidityChecker), the same number of samples, the same k, the same
// edge resolution in metres of footprint travel. Both build an eager
// roadmap: every edge checked at construction (itplan's planner leaves edges
// unchecked until a search needs them; its lazy build is printed beside).
//
// OMPL: R^2 for the point robot, SE(2) with the heading weighted by the
// footprint's bounding radius for the box (so a radian of turning counts as
// far as the footprint's farthest point travels, as in itplan's metric);
// state validity checking resolution set so that its longest valid segment is
// the same `resolution` metres; PRM::growRoadmap (uniform samples, k nearest,
// every motion checked), stopped at exactly N milestones.
//
// OMPL's k is per insertion: each milestone tries the k nearest of those
// before it, and later ones try it, so a vertex ends with about 2k edges;
// itplan's k is the k nearest of all, so a vertex ends with about 1.1k.
// `itplan-2k` (k = 20) is itplan with OMPL's connectivity.
//
// Query: 50 pairs of valid poses, each added to the roadmap with its k
// nearest and searched: itplan's lazy A*, OMPL's PRM::constructSolution (its
// Boost.Graph A*) after its addMilestone; success rate and mean time.
//
// Each eager row also says what share of its accepted edges (2,000 of them,
// spread evenly) collide somewhere between the poses its check looked at,
// found at steps of 2 mm of footprint travel.
//
// Usage: itplan_bench_vs_ompl [--quick] [--csv FILE]
#include "Help.hpp"

#include "support/PerformanceWorlds.hpp"

#include <itplan/geometry/FreeSpace.hpp>
#include <itplan/geometry/Motion.hpp>
#include <itplan/graph/Components.hpp>
#include <itplan/graph/LazySearch.hpp>
#include <itplan/graph/Prm.hpp>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/pending/disjoint_sets.hpp>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

using namespace itplan;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr std::size_t kNeighbours = 10;
constexpr double kResolution = 0.1;
constexpr int kQueries = 50;

struct Result {
  double build_s = 0;       // sampling, neighbours, every edge checked
  double edge_check_s = 0;  // of which checking edges
  long vertices = 0;
  long valid_edges = 0;  // undirected
  long edge_checks = 0;  // motions checked
  long pose_checks = 0;  // validity calls (OMPL only: itplan's happen inside FreeSpace)
  long components = 0;
  double largest = 0;  // share of vertices in the largest component
  double query_s = 0;  // mean
  double query_success = 0;
  double invalid_edges = -1;  // share of the accepted edges with a colliding pose between the checks (eager builds)
};

// Whether some pose along the motion, at steps of 2 mm of footprint travel,
// is invalid: far finer than either planner checks, to find motions that
// pass between the poses a discrete check looks at.
bool collides_between(const geometry::FreeSpace& space, const geometry::Pose2& a, const geometry::Pose2& b) {
  const long steps = geometry::motion_steps(a, b, geometry::bounding_radius(space.agent_type().footprint), 0.002);
  for (long i = 0; i <= steps; ++i)
    if (!space.is_valid(geometry::interpolate(a, b, double(i) / double(steps)))) return true;
  return false;
}

// OMPL's validity: itplan's FreeSpace, counted.
class Validity : public ob::StateValidityChecker {
 public:
  Validity(const ob::SpaceInformationPtr& si, const geometry::FreeSpace& space, bool se2, long& count)
      : ob::StateValidityChecker(si), space_(space), se2_(se2), count_(count) {}
  bool isValid(const ob::State* s) const override {
    ++count_;
    return space_.is_valid(pose_of(s, se2_));
  }
  static geometry::Pose2 pose_of(const ob::State* s, bool se2) {
    if (se2) {
      const auto* p = s->as<ob::SE2StateSpace::StateType>();
      return {p->getX(), p->getY(), p->getYaw()};
    }
    const auto* p = s->as<ob::RealVectorStateSpace::StateType>();
    return {p->values[0], p->values[1], 0.0};
  }

 private:
  const geometry::FreeSpace& space_;
  bool se2_;
  long& count_;
};

// OMPL's discrete motion validator, counted and timed.
class TimedMotions : public ob::DiscreteMotionValidator {
 public:
  TimedMotions(const ob::SpaceInformationPtr& si, long& count, double& seconds)
      : ob::DiscreteMotionValidator(si), count_(count), seconds_(seconds) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const auto t0 = Clock::now();
    const bool ok = ob::DiscreteMotionValidator::checkMotion(a, b);
    seconds_ += seconds_since(t0);
    ++count_;
    return ok;
  }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last) const override {
    return ob::DiscreteMotionValidator::checkMotion(a, b, last);
  }

 private:
  long& count_;
  double& seconds_;
};

// PRM with its query steps reachable: add a milestone, search between two.
class OpenPrm : public og::PRM {
 public:
  using og::PRM::addMilestone;
  using og::PRM::constructSolution;
  using og::PRM::PRM;
  using og::PRM::sameComponent;
};

struct Case {
  std::string world;
  int obstacles;
  bool box;
  long samples;
};

std::vector<geometry::Pose2> query_poses(const geometry::FreeSpace& space) {
  core::Rng rng(99);
  std::vector<geometry::Pose2> out;
  for (int i = 0; i < 2 * kQueries; ++i) out.push_back(*space.sample_valid_pose(rng));
  return out;
}

Result run_itplan(const geometry::FreeSpace& space, const geometry::AgentType& type, long samples, unsigned threads,
                  bool eager, std::size_t k = kNeighbours) {
  Result r;
  graph::Roadmap roadmap;
  const auto t0 = Clock::now();
  core::Rng rng(1);
  std::vector<graph::VertexId> members = graph::add_samples(roadmap, 0, space, samples, rng, {}, threads);
  const graph::LayerIndex index(roadmap, members, graph::heading_weight(type));
  graph::join_k_nearest(roadmap, index, k, type, {}, threads);
  const auto t1 = Clock::now();
  if (eager) r.edge_checks = static_cast<long>(graph::check_motions(roadmap, {&space}, kResolution, {}, threads));
  r.edge_check_s = seconds_since(t1);
  r.build_s = seconds_since(t0);
  r.vertices = static_cast<long>(roadmap.num_vertices());
  if (!eager) return r;
  for (std::uint32_t m = 0; m < roadmap.num_motions(); ++m)
    r.valid_edges += roadmap.verdict(roadmap.motion_edge(m)) == graph::Verdict::valid;
  {
    const std::uint32_t stride = std::max<std::uint32_t>(1, static_cast<std::uint32_t>(r.valid_edges / 2000));
    long tested = 0, bad = 0, seen = 0;
    for (std::uint32_t m = 0; m < roadmap.num_motions(); ++m) {
      const graph::Edge e = roadmap.motion_edge(m);
      if (roadmap.verdict(e) != graph::Verdict::valid || seen++ % stride) continue;
      ++tested;
      bad += collides_between(space, roadmap.vertex(roadmap.source(e)).pose, roadmap.vertex(roadmap.target(e)).pose);
    }
    r.invalid_edges = tested ? double(bad) / double(tested) : 0.0;
  }
  const auto component = graph::motion_components(roadmap);
  std::map<graph::VertexId, long> sizes;
  for (const auto c : component) ++sizes[c];
  r.components = static_cast<long>(sizes.size());
  for (const auto& [c, n] : sizes) r.largest = std::max(r.largest, double(n) / double(component.size()));

  const auto poses = query_poses(space);
  long solved = 0;
  const auto q0 = Clock::now();
  for (int i = 0; i < kQueries; ++i) {
    graph::VertexId ends[2];
    for (int j = 0; j < 2; ++j) {
      graph::VertexData d;
      d.layer = 0;
      d.pose = poses[2 * i + j];
      ends[j] = roadmap.add_vertex(d);
      graph::join_to_layer(roadmap, index, ends[j], k, type);
      for (const auto& [to, e, weight] : roadmap.out_edges(ends[j])) {  // connect as OMPL's addMilestone does: checked
        const auto& a = roadmap.vertex(ends[j]).pose;
        const auto& b = roadmap.vertex(to).pose;
        roadmap.set_verdict(roadmap.edge(e).motion,
                            space.is_motion_valid(a, b, kResolution) ? graph::Verdict::valid : graph::Verdict::invalid);
      }
    }
    std::vector<geometry::FreeSpace> none;
    graph::EdgeValidator validator(none, kResolution);  // every edge is checked already
    const auto path = graph::lazy_shortest_path(roadmap, ends[0], ends[1], validator, graph::SearchAlgorithm::astar,
                                                graph::drive_time_bound(roadmap, ends[1], type.speed));
    solved += path.found;
  }
  r.query_s = seconds_since(q0) / kQueries;
  r.query_success = double(solved) / kQueries;
  return r;
}

Result run_ompl(const geometry::FreeSpace& space, const geometry::AgentType& type, long samples, bool se2) {
  Result r;
  ob::StateSpacePtr state_space;
  const auto& b = space.world().bounds;
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, b.xmin), bounds.setHigh(0, b.xmax), bounds.setLow(1, b.ymin), bounds.setHigh(1, b.ymax);
  const double weight = graph::heading_weight(type);
  if (se2) {
    auto se = std::make_shared<ob::SE2StateSpace>();
    se->setBounds(bounds);
    se->setSubspaceWeight(1, weight);
    state_space = se;
  } else {
    auto rv = std::make_shared<ob::RealVectorStateSpace>(2);
    rv->setBounds(bounds);
    state_space = rv;
  }
  auto si = std::make_shared<ob::SpaceInformation>(state_space);
  si->setStateValidityChecker(std::make_shared<Validity>(si, space, se2, r.pose_checks));
  si->setMotionValidator(std::make_shared<TimedMotions>(si, r.edge_checks, r.edge_check_s));
  si->setStateValidityCheckingResolution(kResolution / state_space->getMaximumExtent());
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  OpenPrm prm(si);
  prm.setMaxNearestNeighbors(kNeighbours);
  prm.setProblemDefinition(pdef);
  prm.setup();
  const auto t0 = Clock::now();
  prm.growRoadmap(
      ob::PlannerTerminationCondition([&] { return prm.milestoneCount() >= static_cast<unsigned long>(samples); }));
  r.build_s = seconds_since(t0);
  r.vertices = static_cast<long>(prm.milestoneCount());
  r.valid_edges = static_cast<long>(prm.edgeCount());
  const auto& g = prm.getRoadmap();
  {
    std::vector<std::size_t> rank(boost::num_vertices(g)), parent(boost::num_vertices(g));
    boost::disjoint_sets<std::size_t*, std::size_t*> sets(rank.data(), parent.data());
    for (std::size_t v = 0; v < boost::num_vertices(g); ++v) sets.make_set(v);
    for (auto [e, end] = boost::edges(g); e != end; ++e) sets.union_set(boost::source(*e, g), boost::target(*e, g));
    std::map<std::size_t, long> sizes;
    for (std::size_t v = 0; v < boost::num_vertices(g); ++v) ++sizes[sets.find_set(v)];
    r.components = static_cast<long>(sizes.size());
    for (const auto& [c, n] : sizes) r.largest = std::max(r.largest, double(n) / double(boost::num_vertices(g)));
  }
  {
    // Up to 2,000 of its edges, spread evenly, checked finely.
    const auto state = get(og::PRM::vertex_state_t(), g);
    const long m = static_cast<long>(boost::num_edges(g));
    const long stride = std::max(1L, m / 2000);
    long tested = 0, bad = 0, i = 0;
    for (auto [e, end] = boost::edges(g); e != end; ++e, ++i) {
      if (i % stride) continue;
      ++tested;
      bad += collides_between(space, Validity::pose_of(state[boost::source(*e, g)], se2),
                              Validity::pose_of(state[boost::target(*e, g)], se2));
    }
    r.invalid_edges = tested ? double(bad) / double(tested) : 0.0;
  }
  const auto poses = query_poses(space);
  long solved = 0;
  ob::State* state = si->allocState();
  const auto q0 = Clock::now();
  for (int i = 0; i < kQueries; ++i) {
    og::PRM::Vertex ends[2];
    for (int j = 0; j < 2; ++j) {
      const auto& p = poses[2 * i + j];
      if (se2) {
        state->as<ob::SE2StateSpace::StateType>()->setXY(p.x, p.y);
        state->as<ob::SE2StateSpace::StateType>()->setYaw(p.theta);
      } else {
        state->as<ob::RealVectorStateSpace::StateType>()->values[0] = p.x;
        state->as<ob::RealVectorStateSpace::StateType>()->values[1] = p.y;
      }
      ends[j] = prm.addMilestone(si->cloneState(state));
    }
    if (prm.sameComponent(ends[0], ends[1]) && prm.constructSolution(ends[0], ends[1])) ++solved;
  }
  r.query_s = seconds_since(q0) / kQueries;
  r.query_success = double(solved) / kQueries;
  si->freeState(state);
  return r;
}

void print_header() {
  std::printf("%-10s %-5s %7s %-13s %9s %9s %10s %10s %8s %9s %7s %7s %9s %6s\n", "world", "robot", "samples",
              "planner", "build_s", "us/sample", "edges/s", "checks/smp", "valid_e", "comps", "largest", "edge_%",
              "query_us", "q_ok");
}

void print(const Case& c, const std::string& who, const Result& r, std::FILE* csv) {
  const double per_sample = 1e6 * r.build_s / std::max(1L, r.vertices);
  const double edges_per_s = r.edge_check_s > 0 ? r.edge_checks / r.edge_check_s : 0;
  std::printf("%-10s %-5s %7ld %-13s %9.4f %9.2f %10.3g %10.1f %8ld %9ld %7.3f %7.1f %9.1f %6.2f", c.world.c_str(),
              c.box ? "box" : "point", c.samples, who.c_str(), r.build_s, per_sample, edges_per_s,
              r.pose_checks > 0 ? double(r.pose_checks) / std::max(1L, r.vertices) : 0.0, r.valid_edges, r.components,
              r.largest, 100 * r.edge_check_s / std::max(1e-12, r.build_s), 1e6 * r.query_s, r.query_success);
  if (r.invalid_edges >= 0) std::printf("  %.2f%% of edges collide", 100 * r.invalid_edges);
  std::printf("\n");
  if (csv)
    std::fprintf(csv, "%s,%s,%ld,%s,%.6f,%ld,%ld,%ld,%ld,%.4f,%.4f,%.8f,%.3f\n", c.world.c_str(),
                 c.box ? "box" : "point", c.samples, who.c_str(), r.build_s, r.vertices, r.valid_edges, r.edge_checks,
                 r.components, r.largest, r.edge_check_s, r.query_s, r.query_success);
}

}  // namespace

int main(int argc, char** argv) {
  if (itplan::bench::help_asked(argc, argv)) return 0;
  bool quick = false;
  std::FILE* csv = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc)
      csv = std::fopen(argv[++i], "w");
    else {
      std::fprintf(stderr, "usage: itplan_bench_vs_ompl [--quick] [--csv FILE]\n");
      return 2;
    }
  }
  if (csv)
    std::fprintf(csv,
                 "world,robot,samples,planner,build_s,vertices,valid_edges,edge_checks,components,largest,edge_check_s,"
                 "query_s,query_success\n");
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(1);
  const std::vector<long> sizes = quick ? std::vector<long>{1000, 4000} : std::vector<long>{1000, 10000, 100000};
  std::vector<std::pair<std::string, double>> cases;
  print_header();
  for (const auto& [world, obstacles] : {std::pair<std::string, int>{"open", 10}, {"cluttered", 400}}) {
    const geometry::World w = bench::performance_world(obstacles);
    for (const bool box : {false, true}) {
      const geometry::AgentType type = box ? bench::box_robot() : bench::point_robot();
      const geometry::FreeSpace space(w, type);
      for (const long n : sizes) {
        const Case c{world, obstacles, box, n};
        const Result ours = run_itplan(space, type, n, 1, true);
        const Result ours2 = run_itplan(space, type, n, 2, true);
        const Result lazy = run_itplan(space, type, n, 1, false);
        const Result doubled = run_itplan(space, type, n, 1, true, 2 * kNeighbours);
        const Result ompl = run_ompl(space, type, n, box);
        print(c, "itplan", ours, csv);
        print(c, "itplan-2k", doubled, csv);
        print(c, "itplan-2thr", ours2, csv);
        print(c, "itplan-lazy", lazy, csv);
        print(c, "ompl", ompl, csv);
        const std::string name = world + "_" + (box ? "box" : "point") + "_" + std::to_string(n);
        std::printf(
            "  ratios itplan/ompl: build %.3f (2k %.3f, 2 threads %.3f, lazy %.3f), per edge check %.3f, query %.3f\n",
            ours.build_s / ompl.build_s, doubled.build_s / ompl.build_s, ours2.build_s / ompl.build_s,
            lazy.build_s / ompl.build_s,
            (ours.edge_check_s / std::max(1L, ours.edge_checks)) / (ompl.edge_check_s / std::max(1L, ompl.edge_checks)),
            ours.query_s / ompl.query_s);
        cases.emplace_back("build_" + name, ours.build_s / ompl.build_s);
        cases.emplace_back("build_2k_" + name, doubled.build_s / ompl.build_s);
        cases.emplace_back("query_" + name, ours.query_s / ompl.query_s);
      }
    }
  }
  if (csv) std::fclose(csv);
  for (const auto& [name, ratio] : cases) std::printf("case %s: itplan/ompl time ratio %.3f\n", name.c_str(), ratio);
  return 0;
}
