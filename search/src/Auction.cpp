#include <itplan/search/Auction.hpp>

#include <cmath>
#include <limits>

namespace itplan::search {

AuctionOutcome run_auction(graph::Roadmap& roadmap, std::vector<Subtask>& subtasks, Fleet& fleet,
                           EdgeValidator& validator, SearchAlgorithm algorithm) {
  AuctionOutcome outcome;
  std::vector<graph::VertexId> at = fleet.at;
  for (std::size_t i = 0; i < subtasks.size(); ++i) {
    Subtask& s = subtasks[i];
    const int previous = i == 0 ? -1 : subtasks[i - 1].robot;
    double best = std::numeric_limits<double>::infinity();
    int winner = -1;
    for (std::size_t r = 0; r < fleet.type.size(); ++r) {
      if (fleet.type[r] != s.type || static_cast<int>(r) == previous) continue;
      const geometry::Pose2 goal = roadmap.vertex(s.vertices.front()).pose;
      const double speed = fleet.speed[r];
      const Heuristic h = [&](graph::VertexId v) {
        const auto& p = roadmap.vertex(v).pose;
        return std::hypot(p.x - goal.x, p.y - goal.y) / speed;
      };
      const Path drive = lazy_shortest_path(roadmap, at[r], s.vertices.front(), validator, algorithm, h,
                                            EdgeFilter{.motion_only = true});
      outcome.searches += drive.searches;
      if (!drive.found) continue;
      const double bid = drive.cost + s.duration;
      if (bid < best) {
        best = bid;
        winner = static_cast<int>(r);
      }
    }
    if (winner < 0) {
      outcome.staffed = false;
      outcome.unstaffed = static_cast<int>(i);
      return outcome;
    }
    s.robot = winner;
    at[winner] = s.vertices.back();
  }
  fleet.at = at;
  return outcome;
}

}  // namespace itplan::search
