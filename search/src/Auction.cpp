#include <itplan/search/Auction.hpp>

#include <limits>

namespace itplan::search {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Bid {
  double finish = kInf, drive = kInf;
  bool exact = false;  // drive from a validated path, else a lower bound
};

// Earliest finish, then shortest drive, then the robot listed first.
bool better(const Bid& a, int ra, const Bid& b, int rb) {
  if (a.finish != b.finish) return a.finish < b.finish;
  if (a.drive != b.drive) return a.drive < b.drive;
  return ra < rb;
}

}  // namespace

AuctionOutcome run_auction(graph::Roadmap& roadmap, std::vector<Subtask>& subtasks, Fleet& fleet,
                           graph::EdgeValidator& validator, graph::SearchAlgorithm algorithm,
                           const core::StopCondition& stop) {
  AuctionOutcome outcome;
  std::vector<graph::VertexId> at = fleet.at;
  std::vector<double> free_at = fleet.free_at;
  double previous_finish = 0.0;  // when the previous subtask's robot reaches the hand-off
  for (std::size_t i = 0; i < subtasks.size(); ++i) {
    Subtask& s = subtasks[i];
    const int previous = i == 0 ? -1 : subtasks[i - 1].robot;
    const double handoff = i == 0 ? 0.0 : subtasks[i - 1].handoff->cost;
    const auto finish_after = [&](int r, double drive) {
      const double arrive = free_at[r] + drive;
      return (i == 0 ? arrive : std::max(arrive, previous_finish) + handoff) + s.duration;
    };
    // Every robot's drive at once: one Dijkstra from the subtask's start over
    // the motions as they stand (motions are symmetric), a lower bound on each
    // drive, since edges not yet checked count as valid. The best bid is then
    // validated (lazy A*); a drive that grows is bid again, until the best
    // bid is exact: the other bids only grow when checked, so it stays best.
    const std::vector<double> bound =
        graph::distances_from(roadmap, s.vertices.front(), graph::EdgeFilter{.motion_only = true}, stop);
    ++outcome.searches;
    std::vector<Bid> bids(fleet.type.size());
    for (std::size_t r = 0; r < fleet.type.size(); ++r) {
      if (fleet.type[r] != s.type || static_cast<int>(r) == previous) continue;
      if (!fleet.excluded.empty() && fleet.excluded[r]) continue;
      const double drive = bound[at[r]];
      if (drive < kInf) bids[r] = {finish_after(static_cast<int>(r), drive), drive, false};
    }
    int winner = -1;
    for (;;) {
      winner = -1;
      for (std::size_t r = 0; r < bids.size(); ++r)
        if (bids[r].finish < kInf && (winner < 0 || better(bids[r], static_cast<int>(r), bids[winner], winner)))
          winner = static_cast<int>(r);
      if (winner < 0 || bids[winner].exact) break;
      const graph::Heuristic h = graph::drive_time_bound(roadmap, s.vertices.front(), fleet.speed[winner]);
      const graph::Path drive = graph::lazy_shortest_path(roadmap, at[winner], s.vertices.front(), validator, algorithm,
                                                          h, graph::EdgeFilter{.motion_only = true}, stop);
      outcome.searches += drive.searches;
      bids[winner] = drive.found ? Bid{finish_after(winner, drive.cost), drive.cost, true} : Bid{};
    }
    if (winner < 0) {
      outcome.staffed = false;
      outcome.unstaffed = static_cast<int>(i);
      return outcome;
    }
    s.robot = winner;
    at[winner] = s.vertices.back();
    free_at[winner] = bids[winner].finish + (s.handoff ? s.handoff->cost : 0.0);
    previous_finish = bids[winner].finish;
  }
  fleet.at = at;
  fleet.free_at = free_at;
  outcome.finish = previous_finish;
  return outcome;
}

}  // namespace itplan::search
