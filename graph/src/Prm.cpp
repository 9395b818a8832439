#include <itplan/graph/Prm.hpp>

#include <itplan/geometry/Motion.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace itplan::graph {
namespace {

// Draws in a row that may fail before sampling gives up: a footprint that
// fits almost nowhere (FreeSpace::sample_valid_pose's default).
constexpr long kMaxFailedDraws = 1000;
// Candidates drawn, then checked in parallel, per round.
constexpr std::size_t kDrawBatch = 4096;
// Fewer items than this a thread are not worth a thread.
constexpr std::size_t kGrain = 512;

std::vector<geometry::Pose2> poses_of(const Roadmap& roadmap, const std::vector<VertexId>& ids) {
  std::vector<geometry::Pose2> out;
  out.reserve(ids.size());
  for (const VertexId v : ids) out.push_back(roadmap.vertex(v).pose);
  return out;
}

// Interleaves the bits of two 16-bit cell coordinates.
std::uint32_t morton(std::uint32_t x, std::uint32_t y) {
  auto spread = [](std::uint32_t v) {
    v &= 0xffff;
    v = (v | (v << 8)) & 0x00ff00ff;
    v = (v | (v << 4)) & 0x0f0f0f0f;
    v = (v | (v << 2)) & 0x33333333;
    v = (v | (v << 1)) & 0x55555555;
    return v;
  };
  return spread(x) | (spread(y) << 1);
}

// Sorts poses along the Z-curve over the bounds; ties keep their draw order.
void morton_sort(std::vector<geometry::Pose2>& poses, const geometry::Bounds& b) {
  auto cell = [](double v, double lo, double extent) {
    const double t = extent > 0.0 ? (v - lo) / extent : 0.0;
    return static_cast<std::uint32_t>(std::clamp(t, 0.0, 1.0) * 65535.0);
  };
  std::vector<std::pair<std::uint32_t, std::uint32_t>> keys(poses.size());  // (code, draw index)
  for (std::uint32_t i = 0; i < poses.size(); ++i)
    keys[i] = {morton(cell(poses[i].x, b.xmin, b.width()), cell(poses[i].y, b.ymin, b.height())), i};
  std::sort(keys.begin(), keys.end());
  std::vector<geometry::Pose2> sorted;
  sorted.reserve(poses.size());
  for (const auto& [code, i] : keys) sorted.push_back(poses[i]);
  poses = std::move(sorted);
}

}  // namespace

LayerIndex::LayerIndex(const Roadmap& roadmap, std::vector<VertexId> members, double weight,
                       const geometry::AgentType* by_motion, double free_area)
    : members_(std::move(members)), poses_(poses_of(roadmap, members_)), index_(poses_, weight) {
  position_.assign(roadmap.num_vertices(), kNone);
  for (std::uint32_t i = 0; i < members_.size(); ++i) position_[members_[i]] = i;
  if (by_motion && !by_motion->holonomic()) {
    by_motion_ = *by_motion;
    positions_.emplace(poses_, 0.0);
    if (!by_motion->reversible() && free_area > 0.0) {
      const double reach = 2.0 * by_motion->kinematics.turning_radius;
      within_two_radii_ = static_cast<std::size_t>(
          std::ceil(static_cast<double>(members_.size()) / free_area * std::numbers::pi * reach * reach));
    }
  }
}

std::vector<VertexId> LayerIndex::nearest(const geometry::Pose2& pose, std::size_t k, VertexId exclude) const {
  const long skip = exclude < position_.size() && position_[exclude] != kNone ? position_[exclude] : -1;
  if (by_motion_) return nearest_by_motion(pose, k, skip);
  std::vector<VertexId> out;
  for (const std::uint32_t i : index_.nearest(pose, k, skip)) out.push_back(members_[i]);
  return out;
}

std::vector<VertexId> LayerIndex::nearest_by_motion(const geometry::Pose2& pose, std::size_t k, long skip) const {
  // Ties by member index, so that the result does not depend on the tree.
  std::vector<std::pair<double, std::uint32_t>> by_time;
  const std::size_t least = kMotionCandidates * k;
  const std::size_t candidates = std::max(least, std::min(within_two_radii_, kMaxMotionCandidates * k));
  // Beyond the least, only those within two radii (nearest first).
  const double reach = 2.0 * by_motion_->kinematics.turning_radius;
  for (const std::uint32_t i : positions_->nearest(pose, candidates, skip)) {
    if (by_time.size() >= least && std::hypot(poses_[i].x - pose.x, poses_[i].y - pose.y) > reach) break;
    by_time.emplace_back(geometry::motion_duration(*by_motion_, pose, poses_[i]), i);
  }
  const std::size_t keep = std::min(k, by_time.size());
  std::partial_sort(by_time.begin(), by_time.begin() + static_cast<std::ptrdiff_t>(keep), by_time.end());
  std::vector<VertexId> out;
  for (std::size_t j = 0; j < keep; ++j) out.push_back(members_[by_time[j].second]);
  return out;
}

double heading_weight(const geometry::AgentType& type) { return geometry::bounding_radius(type.footprint); }

std::vector<VertexId> add_samples(Roadmap& roadmap, int layer, const geometry::FreeSpace& space, long count,
                                  core::Rng& rng, const core::StopCondition& stop, unsigned threads) {
  std::vector<geometry::Pose2> poses;
  poses.reserve(count > 0 ? count : 0);
  std::vector<std::optional<geometry::Pose2>> candidates;
  std::vector<char> valid;
  long failed = 0;  // draws in a row that were invalid
  bool exhausted = false;
  while (static_cast<long>(poses.size()) < count && !exhausted) {
    stop.check();
    // Twice what is left (most draws inside the free regions are valid), within bounds.
    const std::size_t wanted = static_cast<std::size_t>(count) - poses.size();
    const std::size_t batch = std::clamp<std::size_t>(2 * wanted, 64, kDrawBatch);
    const core::Rng before = rng;
    candidates.clear();
    for (std::size_t i = 0; i < batch; ++i) candidates.push_back(space.sample_pose(rng));
    valid.assign(batch, 0);
    parallel_ranges(batch, threads, kGrain / 4, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) valid[i] = candidates[i] && space.is_valid(*candidates[i]);
    });
    // Take them in draw order, as one thread would, and stop where it would.
    std::size_t used = 0;
    for (; used < batch; ++used) {
      if (!candidates[used]) {  // no free area at all
        exhausted = true;
        break;
      }
      if (valid[used]) {
        poses.push_back(*candidates[used]);
        failed = 0;
      } else if (++failed == kMaxFailedDraws) {
        exhausted = true;
      }
      if (exhausted || static_cast<long>(poses.size()) == count) {
        ++used;
        break;
      }
    }
    // Leave the generator where one thread drawing `used` candidates would.
    if (used < batch) {
      rng = before;
      for (std::size_t i = 0; i < used; ++i) space.sample_pose(rng);
    }
  }
  morton_sort(poses, space.world().bounds);
  std::vector<VertexId> out;
  out.reserve(poses.size());
  for (const auto& pose : poses) {
    VertexData data;
    data.layer = layer;
    data.pose = pose;
    data.role = VertexRole::roadmap;
    out.push_back(roadmap.add_vertex(data));
  }
  return out;
}

void join_k_nearest(Roadmap& roadmap, const LayerIndex& layer, std::size_t k, const geometry::AgentType& type,
                    const core::StopCondition& stop, unsigned threads) {
  const std::vector<VertexId>& members = layer.members();
  const std::size_t n = members.size();
  // Every member's neighbours first (k slots each, kNone where fewer), in parallel.
  std::vector<VertexId> neighbours(n * k, kNone);
  parallel_ranges(n, threads, kGrain, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      if (i % 256 == 255) stop.check();
      const VertexId v = members[i];
      const auto found = layer.nearest(roadmap.vertex(v).pose, k, v);
      std::copy(found.begin(), found.end(), neighbours.begin() + static_cast<std::ptrdiff_t>(i * k));
    }
  });
  // Which pairs will be joined, as adding them in member order would decide
  // (a pair is skipped when already joined: before, or by the other end's
  // own list earlier), so that the arrays grow once, to their exact size.
  std::vector<std::uint32_t> index_of(roadmap.num_vertices(), kNone);
  for (std::uint32_t i = 0; i < n; ++i) index_of[members[i]] = i;
  auto lists = [&](std::size_t i, VertexId v) {
    const auto begin = neighbours.begin() + static_cast<std::ptrdiff_t>(i * k);
    return std::find(begin, begin + static_cast<std::ptrdiff_t>(k), v) != begin + static_cast<std::ptrdiff_t>(k);
  };
  std::vector<char> joins(n * k, 0);
  std::vector<std::uint32_t> degree(roadmap.num_vertices(), 0);
  std::size_t motions = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const VertexId v = members[i];
    for (std::size_t j = 0; j < k; ++j) {
      const VertexId u = neighbours[i * k + j];
      if (u == kNone || u == v || roadmap.joined(v, u)) continue;
      const std::uint32_t ui = index_of[u];
      if (ui != kNone && ui < i && lists(ui, v)) continue;  // u joined v already
      joins[i * k + j] = 1;
      ++motions, ++degree[v], ++degree[u];
    }
  }
  // A Dubins car's pair is two one-way motions.
  roadmap.reserve(roadmap.num_vertices(), roadmap.num_edges() + 2 * motions,
                  roadmap.num_motions() + (type.reversible() ? 1 : 2) * motions);
  for (VertexId v = 0; v < degree.size(); ++v)
    if (degree[v]) roadmap.reserve_out_edges(v, degree[v]);
  for (std::size_t i = 0; i < n; ++i) {
    const VertexId v = members[i];
    for (std::size_t j = 0; j < k; ++j) {
      if (!joins[i * k + j]) continue;
      const VertexId u = neighbours[i * k + j];
      add_type_motion(roadmap, type, v, u);
    }
  }
}

std::uint32_t add_type_motion(Roadmap& roadmap, const geometry::AgentType& type, VertexId a, VertexId b) {
  const geometry::Pose2& p = roadmap.vertex(a).pose;
  const geometry::Pose2& q = roadmap.vertex(b).pose;
  if (type.reversible()) return roadmap.add_motion(a, b, geometry::motion_duration(type, p, q));
  const std::uint32_t id = roadmap.add_one_way_motion(a, b, geometry::motion_duration(type, p, q));
  roadmap.add_one_way_motion(b, a, geometry::motion_duration(type, q, p));
  return id;
}

void join_to_layer(Roadmap& roadmap, const LayerIndex& layer, VertexId v, std::size_t k,
                   const geometry::AgentType& type) {
  const geometry::Pose2 pose = roadmap.vertex(v).pose;
  for (const VertexId u : layer.nearest(pose, k, v)) {
    if (u == v || roadmap.joined(v, u)) continue;
    add_type_motion(roadmap, type, v, u);
  }
}

std::size_t check_motions(Roadmap& roadmap, const std::vector<const geometry::FreeSpace*>& spaces, double resolution,
                          const core::StopCondition& stop, unsigned threads) {
  std::vector<std::uint32_t> todo;
  for (std::uint32_t m = 0; m < roadmap.num_motions(); ++m) {
    const Edge e = roadmap.motion_edge(m);
    if (e.id == kNone) continue;  // dropped (Roadmap::compact)
    const int layer = roadmap.vertex(roadmap.source(e)).layer;
    if (roadmap.verdict(e) == Verdict::unchecked && layer >= 0 && static_cast<std::size_t>(layer) < spaces.size() &&
        spaces[layer])
      todo.push_back(m);
  }
  std::vector<Verdict> verdicts(todo.size());
  parallel_ranges(todo.size(), threads, kGrain / 8, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      if (i % 64 == 63) stop.check();
      const Edge e = roadmap.motion_edge(todo[i]);
      const VertexData& a = roadmap.vertex(roadmap.source(e));
      const VertexData& b = roadmap.vertex(roadmap.target(e));
      verdicts[i] = spaces[a.layer]->is_motion_valid(a.pose, b.pose, resolution) ? Verdict::valid : Verdict::invalid;
    }
  });
  for (std::size_t i = 0; i < todo.size(); ++i) roadmap.set_verdict(todo[i], verdicts[i]);
  return todo.size();
}

}  // namespace itplan::graph
