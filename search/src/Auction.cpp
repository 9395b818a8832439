#include <itplan/search/Auction.hpp>

#include <itplan/core/Numbers.hpp>
#include <itplan/graph/DistanceFront.hpp>

#include <algorithm>
#include <limits>
#include <unordered_map>

namespace itplan::search {
namespace {

using core::kInf;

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
                           const core::StopCondition& stop, double release) {
  AuctionOutcome outcome;
  std::vector<graph::VertexId> at = fleet.at;
  std::vector<double> free_at = fleet.free_at;
  double previous_finish = 0.0;  // when the previous subtask's robot reaches the hand-off
  for (std::size_t i = 0; i < subtasks.size(); ++i) {
    Subtask& s = subtasks[i];
    const int previous = i == 0 ? -1 : subtasks[i - 1].robot;
    const double handoff = i == 0 ? 0.0 : subtasks[i - 1].handoff->cost;
    // When robot r, driving `drive`, could take the payload over (or pick it up), and finish.
    const auto takes_over = [&](int r, double drive) {
      return std::max(free_at[r] + drive, i == 0 ? release : previous_finish);
    };
    const auto finish_after = [&](int r, double drive) { return takes_over(r, drive) + handoff + s.duration; };
    // Every robot's drive at once: one Dijkstra from the subtask's start over
    // the motions as they stand (motions are symmetric), a lower bound on each
    // drive, since edges not yet checked count as valid. It grows only until
    // no robot farther out could win (every unsettled robot's drive is at
    // least its radius). The best bid is then validated (lazy A*); a drive
    // that grows is bid again, until the best bid is exact: the other bids
    // only grow when checked, so it stays best.
    graph::DistanceFront front(roadmap, s.vertices.front(), graph::EdgeFilter{.motion_only = true});
    ++outcome.searches;
    std::vector<int> waiting;  // robots that may bid, not yet reached by the front, soonest free first
    std::unordered_map<graph::VertexId, std::vector<int>> at_vertex;
    for (std::size_t r = 0; r < fleet.type.size(); ++r) {
      if (fleet.type[r] != s.type || static_cast<int>(r) == previous) continue;
      if (!fleet.excluded.empty() && fleet.excluded[r]) continue;
      const bool reserved = !fleet.reserved.empty() && fleet.reserved[r];
      if (s.carrier >= 0 ? s.carrier != static_cast<int>(r) : reserved) continue;
      waiting.push_back(static_cast<int>(r));
      at_vertex[at[r]].push_back(static_cast<int>(r));
    }
    std::stable_sort(waiting.begin(), waiting.end(), [&](int a, int b) { return free_at[a] < free_at[b]; });
    std::vector<char> reached(fleet.type.size(), 0);
    std::size_t soonest = 0;  // waiting[soonest] is the soonest free robot not reached
    // Whether bid b beats every robot not yet reached: each drives
    // at least the front's radius, and finishes no sooner than the soonest
    // free of them would at that drive.
    const auto beats_the_rest = [&](const Bid& b) {
      while (soonest < waiting.size() && reached[waiting[soonest]]) ++soonest;
      if (soonest == waiting.size()) return true;
      const double rest = finish_after(waiting[soonest], front.radius());
      return b.finish < rest || (b.finish == rest && b.drive < front.radius());
    };
    std::vector<Bid> bids(fleet.type.size());
    std::vector<int> bidders;  // the robots reached
    int winner = -1;
    const auto consider = [&](int r) {
      if (bids[r].finish < kInf && (winner < 0 || better(bids[r], r, bids[winner], winner))) winner = r;
    };
    for (;;) {
      if (winner < 0 || !beats_the_rest(bids[winner])) {
        // A robot farther out may still win: the front grows.
        const graph::VertexId v = front.settle_next(stop);
        if (v == graph::kNone) {
          if (winner < 0) break;
          soonest = waiting.size();  // the robots not reached cannot reach the subtask
        } else if (const auto here = at_vertex.find(v); here != at_vertex.end()) {
          for (const int r : here->second) {
            reached[r] = 1;
            bidders.push_back(r);
            bids[r] = {finish_after(r, front.bound(v)), front.bound(v), false};
            consider(r);
          }
        }
        continue;
      }
      if (bids[winner].exact) break;
      const graph::Heuristic h = graph::drive_time_bound(roadmap, s.vertices.front(), fleet.speed[winner]);
      const graph::Path drive = graph::lazy_shortest_path(roadmap, at[winner], s.vertices.front(), validator, algorithm,
                                                          h, graph::EdgeFilter{.motion_only = true}, stop);
      outcome.searches += drive.searches;
      bids[winner] = drive.found ? Bid{finish_after(winner, drive.cost), drive.cost, true} : Bid{};
      if (drive.found && i > 0 && fleet.free_to_stand) {
        // The hand-off waits until its place is free for the receiver (which only adds to the bound).
        const double start = fleet.free_to_stand(s.vertices.front(), winner, takes_over(winner, drive.cost), handoff);
        bids[winner].finish = start < kInf ? start + handoff + s.duration : kInf;
      }
      winner = -1;
      for (const int r : bidders) consider(r);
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
