#include <itplan/search/Auction.hpp>

#include <limits>

namespace itplan::search {

AuctionOutcome run_auction(graph::Roadmap& roadmap, std::vector<Subtask>& subtasks, Fleet& fleet,
                           graph::EdgeValidator& validator, graph::SearchAlgorithm algorithm,
                           const geometry::StopCondition& stop) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  AuctionOutcome outcome;
  std::vector<graph::VertexId> at = fleet.at;
  std::vector<double> free_at = fleet.free_at;
  double previous_finish = 0.0;  // when the previous subtask's robot reaches the hand-off
  for (std::size_t i = 0; i < subtasks.size(); ++i) {
    Subtask& s = subtasks[i];
    const int previous = i == 0 ? -1 : subtasks[i - 1].robot;
    const double handoff = i == 0 ? 0.0 : subtasks[i - 1].handoff->cost;
    double best_finish = kInf, best_drive = kInf;
    int winner = -1;
    for (std::size_t r = 0; r < fleet.type.size(); ++r) {
      if (fleet.type[r] != s.type || static_cast<int>(r) == previous) continue;
      if (!fleet.excluded.empty() && fleet.excluded[r]) continue;
      const graph::Heuristic h = graph::drive_time_bound(roadmap, s.vertices.front(), fleet.speed[r]);
      const graph::Path drive = graph::lazy_shortest_path(roadmap, at[r], s.vertices.front(), validator, algorithm, h,
                                                          graph::EdgeFilter{.motion_only = true}, stop);
      outcome.searches += drive.searches;
      if (!drive.found) continue;
      const double arrive = free_at[r] + drive.cost;
      const double start = i == 0 ? arrive : std::max(arrive, previous_finish) + handoff;
      const double finish = start + s.duration;
      if (finish < best_finish || (finish == best_finish && drive.cost < best_drive)) {
        best_finish = finish;
        best_drive = drive.cost;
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
    free_at[winner] = best_finish + (s.handoff ? s.handoff->cost : 0.0);
    previous_finish = best_finish;
  }
  fleet.at = at;
  fleet.free_at = free_at;
  outcome.finish = previous_finish;
  return outcome;
}

}  // namespace itplan::search
