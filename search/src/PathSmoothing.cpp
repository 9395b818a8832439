#include <itplan/search/PathSmoothing.hpp>

#include <itplan/core/Rng.hpp>
#include <itplan/geometry/Motion.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace itplan::search {
namespace {

using geometry::Pose2;

// A change must make the path quicker by more than rounding.
constexpr double kGain = 1e-9;
// Random shortcuts tried per free pose of a path, and at most in all.
constexpr long kShortcutsPerPose = 4;
constexpr long kMaxShortcuts = 240;

struct Node {
  Pose2 pose;
  graph::VertexId id = graph::kNone;  // the roadmap vertex it is, if any
};

class Smoother {
 public:
  Smoother(const geometry::FreeSpace& space, double resolution, std::uint64_t seed, SmoothingStats& stats,
           const core::StopCondition& stop)
      : space_(space), type_(space.agent_type()), resolution_(resolution), rng_(seed), stats_(stats), stop_(stop) {}

  // Smooths p between its first `front` and last `back` nodes (kept as they are).
  void run(std::vector<Node>& p, std::size_t front, std::size_t back) {
    front_ = std::max<std::size_t>(front, 1), back_ = std::max<std::size_t>(back, 1);
    if (front_ + back_ > p.size()) return;  // nothing between the fixed runs
    greedy(p);
    shortcuts(p);
    greedy(p);
    for (int pass = 0; pass < 2; ++pass) headings(p);
    greedy(p);
  }

 private:
  double cost(const Pose2& a, const Pose2& b) const { return geometry::motion_duration(type_, a, b); }
  double cost_of(const std::vector<Node>& p, std::size_t i, std::size_t j) const {
    double c = 0.0;
    for (std::size_t k = i; k < j; ++k) c += cost(p[k].pose, p[k + 1].pose);
    return c;
  }
  bool valid(const Pose2& a, const Pose2& b) {
    ++stats_.checks;
    return space_.is_motion_valid(a, b, resolution_);
  }
  // The free part: from the last fixed node at the front to the first at the back.
  std::size_t lo() const { return front_ - 1; }
  std::size_t hi(const std::vector<Node>& p) const { return p.size() - back_; }

  // The pose a fraction f along the type's motion from a to b.
  Pose2 along(const Pose2& a, const Pose2& b, double f) const {
    if (type_.holonomic()) return geometry::interpolate(a, b, f);
    const geometry::Curve c = geometry::motion_curve(type_, a, b);
    return c.at(f * c.length());
  }

  bool joins(const std::vector<Node>& p, std::size_t i, std::size_t j) {
    return cost(p[i].pose, p[j].pose) < cost_of(p, i, j) - kGain && valid(p[i].pose, p[j].pose);
  }

  // From each node, on to the farthest node it joins directly (the last
  // first, then by doubling and halving: O(log n) checks a node, not O(n)).
  void greedy(std::vector<Node>& p) {
    const std::size_t end = hi(p);
    std::vector<Node> out(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(lo()) + 1);
    std::size_t i = lo();
    while (i < end) {
      stop_.check();
      std::size_t next = i + 1;
      if (end > i + 1 && joins(p, i, end)) {
        next = end;
      } else if (end > i + 2) {
        std::size_t good = i + 1, bad = end;
        for (std::size_t step = 2; i + step < end; step *= 2) {
          if (!joins(p, i, i + step)) {
            bad = i + step;
            break;
          }
          good = i + step;
        }
        while (bad - good > 1) {
          const std::size_t mid = good + (bad - good) / 2;
          (joins(p, i, mid) ? good : bad) = mid;
        }
        next = good;
      }
      if (next > i + 1) ++stats_.improved;
      out.push_back(p[next]);
      i = next;
    }
    out.insert(out.end(), p.begin() + static_cast<std::ptrdiff_t>(end) + 1, p.end());
    p = std::move(out);
  }

  // Two random points along the path joined directly where that is quicker.
  void shortcuts(std::vector<Node>& p) {
    const long tries = std::min(kMaxShortcuts, kShortcutsPerPose * static_cast<long>(hi(p) - lo() + 1));
    for (long t = 0; t < tries; ++t) {
      stop_.check();
      const std::size_t segments = hi(p) - lo();
      if (segments < 2) return;
      std::size_t a = lo() + static_cast<std::size_t>(rng_.below(segments));
      std::size_t b = lo() + static_cast<std::size_t>(rng_.below(segments));
      if (a == b) continue;
      if (a > b) std::swap(a, b);
      const Pose2 from = along(p[a].pose, p[a + 1].pose, rng_.uniform01());
      const Pose2 to = along(p[b].pose, p[b + 1].pose, rng_.uniform01());
      const double now = cost_of(p, a, b + 1);
      const double then = cost(p[a].pose, from) + cost(from, to) + cost(to, p[b + 1].pose);
      if (!(then < now - kGain)) continue;
      if (!valid(from, to) || !valid(p[a].pose, from) || !valid(to, p[b + 1].pose)) continue;
      p.erase(p.begin() + static_cast<std::ptrdiff_t>(a) + 1, p.begin() + static_cast<std::ptrdiff_t>(b) + 1);
      p.insert(p.begin() + static_cast<std::ptrdiff_t>(a) + 1, {Node{from}, Node{to}});
      ++stats_.improved;
    }
  }

  // Each free pose's heading set where its two motions are quickest: a
  // holonomic robot turns along the way in proportion to the distance; a car
  // faces along the path (or against it, in reverse).
  void headings(std::vector<Node>& p) {
    for (std::size_t k = lo() + 1; k < hi(p); ++k) {
      stop_.check();
      const Pose2 &a = p[k - 1].pose, &b = p[k + 1].pose;
      Pose2 q = p[k].pose;
      std::vector<double> options;
      if (type_.holonomic()) {
        const double d1 = std::hypot(q.x - a.x, q.y - a.y), d2 = std::hypot(b.x - q.x, b.y - q.y);
        const double w = d1 + d2 > 0.0 ? d1 / (d1 + d2) : 0.5;
        options = {a.theta + w * geometry::angle_difference(a.theta, b.theta), a.theta, b.theta};
      } else {
        const double tangent = std::atan2(b.y - a.y, b.x - a.x);
        const double in = std::atan2(q.y - a.y, q.x - a.x), out = std::atan2(b.y - q.y, b.x - q.x);
        options = {tangent, in + 0.5 * geometry::angle_difference(in, out), in, out};
        if (type_.reversible())
          for (std::size_t i = 0, n = options.size(); i < n; ++i) options.push_back(options[i] + std::numbers::pi);
      }
      double best = cost(a, q) + cost(q, b);
      for (const double theta : options) {
        const Pose2 c{q.x, q.y, geometry::wrap_angle(theta)};
        const double then = cost(a, c) + cost(c, b);
        if (!(then < best - kGain) || !valid(a, c) || !valid(c, b)) continue;
        best = then;
        p[k] = Node{c};
        ++stats_.improved;
      }
    }
  }

  const geometry::FreeSpace& space_;
  const geometry::AgentType& type_;
  double resolution_;
  core::Rng rng_;
  SmoothingStats& stats_;
  const core::StopCondition& stop_;
  std::size_t front_ = 1, back_ = 1;
};

// The poses a plan writes for the motions through `poses`.
std::vector<Pose2> written_path(const geometry::AgentType& type, const std::vector<Pose2>& poses, double resolution) {
  if (type.holonomic() || poses.size() < 2) return poses;
  std::vector<Pose2> out{poses.front()};
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const auto samples = geometry::motion_samples(type, poses[i - 1], poses[i], resolution);
    for (std::size_t k = 1; k < samples.size(); ++k) out.push_back(samples[k].pose);
  }
  return out;
}

}  // namespace

std::vector<Pose2> smooth_path(const std::vector<Pose2>& path, std::size_t fixed_front, std::size_t fixed_back,
                               const geometry::FreeSpace& space, double resolution, std::uint64_t seed,
                               SmoothingStats& stats, const core::StopCondition& stop) {
  std::vector<Node> nodes;
  for (const auto& p : path) nodes.push_back({p});
  Smoother(space, resolution, seed, stats, stop).run(nodes, fixed_front, fixed_back);
  std::vector<Pose2> out;
  for (const auto& n : nodes) out.push_back(n.pose);
  return out;
}

void smooth_subtasks(graph::Roadmap& roadmap, std::vector<Subtask>& subtasks,
                     const std::vector<geometry::FreeSpace>& spaces, double resolution, std::uint64_t seed,
                     SmoothingStats& stats, const core::StopCondition& stop) {
  for (std::size_t i = 0; i < subtasks.size(); ++i) {
    Subtask& s = subtasks[i];
    const geometry::FreeSpace& space = spaces[static_cast<std::size_t>(s.type)];
    const geometry::AgentType& type = space.agent_type();
    stats.before += s.duration;
    const std::size_t n = s.vertices.size();
    const bool on_layer = std::all_of(s.vertices.begin(), s.vertices.end(),
                                      [&](graph::VertexId v) { return roadmap.vertex(v).layer == s.type; });
    if (on_layer && n >= 2) {
      // Kept: the motion out of the interaction pose a subtask starts at, and
      // the one into the pose it hands over at (the template's approach).
      const auto at_handoff = [&](graph::VertexId v) {
        return roadmap.vertex(v).role == graph::VertexRole::interaction;
      };
      const std::size_t front = at_handoff(s.vertices.front()) ? 2 : 1;
      const std::size_t back = at_handoff(s.vertices.back()) ? 2 : 1;
      std::vector<Node> nodes;
      for (const auto v : s.vertices) nodes.push_back({roadmap.vertex(v).pose, v});
      Smoother(space, resolution, core::derive_seed(seed, core::SeedStream::path_smoothing, i), stats, stop)
          .run(nodes, front, back);
      ++stats.paths;
      s.vertices.clear();
      for (const Node& node : nodes) {
        graph::VertexId id = node.id;
        if (id == graph::kNone) {
          graph::VertexData data;
          data.pose = node.pose;
          data.layer = s.type;
          id = roadmap.add_vertex(data);
        }
        s.vertices.push_back(id);
      }
      s.duration = 0.0;
      for (std::size_t k = 1; k < s.vertices.size(); ++k)
        s.duration +=
            geometry::motion_duration(type, roadmap.vertex(s.vertices[k - 1]).pose, roadmap.vertex(s.vertices[k]).pose);
    }
    stats.after += s.duration;
  }
  write_subtask_paths(roadmap, subtasks, spaces, resolution);
}

void write_subtask_paths(const graph::Roadmap& roadmap, std::vector<Subtask>& subtasks,
                         const std::vector<geometry::FreeSpace>& spaces, double resolution) {
  for (Subtask& s : subtasks) {
    std::vector<Pose2> poses;
    for (const auto v : s.vertices) poses.push_back(roadmap.vertex(v).pose);
    s.path = written_path(spaces[static_cast<std::size_t>(s.type)].agent_type(), poses, resolution);
  }
}

}  // namespace itplan::search
