// The reservation table's spatial hash: each reserved trajectory cut into
// segments that stray little from one straight motion, each segment in the
// grid cells its swept box covers, and the candidates a query box meets.
// Entries of a trajectory replaced stay until a rehash drops them.
#include <itplan/Error.hpp>
#include <itplan/schedule/Reservations.hpp>

#include "MotionBounds.hpp"

#include <itplan/geometry/FootprintDistance.hpp>
#include <itplan/geometry/Motion.hpp>

#include <algorithm>
#include <cmath>

namespace itplan::schedule {

using namespace motion_bounds;  // NOLINT(google-build-using-namespace): this file's own arithmetic

void Reservations::reserve(int robot, Trajectory trajectory) {
  if (trajectory.empty()) throw UsageError("Reservations::reserve: empty trajectory");
  Booking& b = robots_[robot];
  // Points both trajectories share keep their segments (and hash entries).
  const auto& old = b.trajectory.points();
  const auto& now = trajectory.points();
  std::size_t same = 0;
  while (same < old.size() && same < now.size() && old[same].t == now[same].t && old[same].pose == now[same].pose)
    ++same;
  b.trajectory = std::move(trajectory);
  const bool unchanged = same == old.size() && same == now.size() && !b.segments.empty();
  if (unchanged) return;
  // A segment is kept when every point its run was chosen from is shared,
  // so the segments are those indexing the whole trajectory would give.
  std::size_t keep = 0;
  while (keep < b.segments.size() && !b.segments[keep].tail && b.segments[keep].from + kMaxPointsMerged < same) ++keep;
  index(robot, keep);
}

void Reservations::append_segments(int robot, const Trajectory& trajectory, std::size_t from, std::uint32_t& next_id,
                                   std::vector<Segment>& out) const {
  const auto& pts = trajectory.points();
  // A run of points the robot strays from by at most a quarter of its share
  // of the pair margin is one segment, checked with that much more clearance.
  const double most = 0.25 * h_ * movers_[robot].point_speed, radius = movers_[robot].radius;
  for (std::size_t i = from; i + 1 < pts.size();) {
    const Run run = longest_run(pts, i, kMaxPointsMerged, most, radius);
    out.push_back({pts[i].t, pts[run.end].t, pts[i].pose, pts[run.end].pose, false, next_id++, run.slack,
                   static_cast<std::uint32_t>(i)});
    i = run.end;
  }
  out.push_back({pts.back().t, kInf, pts.back().pose, pts.back().pose, true, next_id++, 0.0,
                 static_cast<std::uint32_t>(pts.size() - 1)});
}

void Reservations::index(int robot, std::size_t keep) {
  Booking& b = robots_[robot];
  const std::size_t from = keep < b.segments.size() ? b.segments[keep].from : 0;
  for (std::size_t s = keep; s < b.segments.size(); ++s) live_entries_ -= b.segments[s].entries;
  b.segments.resize(keep);
  append_segments(robot, b.trajectory, from, next_id_, b.segments);
  for (std::size_t s = keep; s < b.segments.size(); ++s) hash_segment(robot, s);
  first_current_[robot] = std::min(first_current_[robot], keep);
  pass_past(robot);
  // Replaced segments leave stale entries behind: a session replanning all
  // day would scan ever more of them, so the hash is rebuilt once they
  // outnumber the live ones.
  if (entries_ > 2 * live_entries_ + kStaleEntriesKept) rehash();
}

void Reservations::forget_before(double t) {
  if (!(t > horizon_)) return;
  horizon_ = t;
  for (std::size_t r = 0; r < robots_.size(); ++r) pass_past(static_cast<int>(r));
  // The past is gone for good: rebuilt from the live entries (a session's
  // few thousand) once it outnumbers them, not after the thousands of stale
  // entries replaced trajectories may leave.
  if (entries_ > 2 * live_entries_ + kPastEntriesKept) rehash();
}

void Reservations::pass_past(int robot) {
  auto& segments = robots_[robot].segments;
  std::size_t& s = first_current_[robot];
  // Segments lie in time order: the past ones come first. Their entries go stale.
  for (; s < segments.size() && past(segments[s]); ++s) {
    live_entries_ -= segments[s].entries;
    segments[s].entries = 0;
  }
}

void Reservations::hash_segment(int robot, std::size_t s) {
  Segment& seg = robots_[robot].segments[s];
  if (past(seg)) {
    seg.entries = 0;
    return;
  }
  const double r = movers_[robot].radius + seg.slack;
  const Entry e{static_cast<std::uint32_t>(robot), static_cast<std::uint32_t>(s), seg.id};
  const long cx0 = static_cast<long>(std::floor((std::min(seg.a.x, seg.b.x) - r) / cell_));
  const long cx1 = static_cast<long>(std::floor((std::max(seg.a.x, seg.b.x) + r) / cell_));
  const long cy0 = static_cast<long>(std::floor((std::min(seg.a.y, seg.b.y) - r) / cell_));
  const long cy1 = static_cast<long>(std::floor((std::max(seg.a.y, seg.b.y) + r) / cell_));
  if ((cx1 - cx0 + 1) * (cy1 - cy0 + 1) > kMaxCellsPerSegment) {
    big_.push_back(e);
    seg.entries = 1;
  } else {
    for (long cx = cx0; cx <= cx1; ++cx)
      for (long cy = cy0; cy <= cy1; ++cy) cells_[key(cx, cy)].push_back(e);
    seg.entries = static_cast<std::uint32_t>((cx1 - cx0 + 1) * (cy1 - cy0 + 1));
  }
  entries_ += seg.entries;
  live_entries_ += seg.entries;
}

void Reservations::rehash() {
  // Queries sort what they find by robot and segment, so the order of
  // entries in a cell, which this changes, changes no answer.
  for (auto& [cell, entries] : cells_) entries.clear();
  big_.clear();
  entries_ = live_entries_ = 0;
  for (std::size_t r = 0; r < robots_.size(); ++r)
    for (std::size_t s = first_current_[r]; s < robots_[r].segments.size(); ++s) hash_segment(static_cast<int>(r), s);
  std::erase_if(cells_, [](const auto& cell) { return cell.second.empty(); });
}

bool Reservations::live(const Entry& e) const {
  const auto& segments = robots_[e.robot].segments;
  return e.segment < segments.size() && segments[e.segment].id == e.id && !past(segments[e.segment]);
}

void Reservations::candidates(int viewer, const Box& box, double t0, double t1, std::vector<Near>& out) const {
  out.clear();
  auto take = [&](const Entry& e) {
    if (static_cast<int>(e.robot) == viewer || !live(e)) return;
    const Segment& seg = robots_[e.robot].segments[e.segment];
    if (seg.t1 >= t0 && seg.t0 <= t1) out.push_back({static_cast<int>(e.robot), &seg});
  };
  for (const Entry& e : big_) take(e);
  const double grow = reach_;  // the cells already hold each robot's radius; this covers the viewer's and the margin
  const long cx0 = static_cast<long>(std::floor((box.x0 - grow) / cell_));
  const long cx1 = static_cast<long>(std::floor((box.x1 + grow) / cell_));
  const long cy0 = static_cast<long>(std::floor((box.y0 - grow) / cell_));
  const long cy1 = static_cast<long>(std::floor((box.y1 + grow) / cell_));
  if ((cx1 - cx0 + 1) * (cy1 - cy0 + 1) > kMaxCellsPerSegment) {
    for (std::size_t j = 0; j < robots_.size(); ++j)
      for (std::size_t s = first_current_[j]; s < robots_[j].segments.size(); ++s) {
        const Segment& seg = robots_[j].segments[s];
        if (static_cast<int>(j) != viewer && seg.t1 >= t0 && seg.t0 <= t1) out.push_back({static_cast<int>(j), &seg});
      }
  } else {
    for (long cx = cx0; cx <= cx1; ++cx)
      for (long cy = cy0; cy <= cy1; ++cy)
        if (const auto it = cells_.find(key(cx, cy)); it != cells_.end())
          for (const Entry& e : it->second) take(e);
  }
  // Segments of one robot lie in its vector in time order: sort by robot, then by address.
  std::sort(out.begin(), out.end(), [](const Near& a, const Near& b) {
    return a.robot != b.robot ? a.robot < b.robot : a.segment < b.segment;
  });
  out.erase(std::unique(out.begin(), out.end(), [](const Near& a, const Near& b) { return a.segment == b.segment; }),
            out.end());
}

}  // namespace itplan::schedule
