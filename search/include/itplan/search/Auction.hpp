// Subtask assignment by a single-item auction (Section IV-F; Gerkey and
// Mataric 2002): subtasks in time order; every robot of the subtask's type
// bids the time at which it would finish the subtask: from when and where it
// is free (after its earlier work), it drives on its type's roadmap to the
// subtask's start, waits for the payload (and the hand-off) if it is early,
// and carries it. The earliest finish wins, then the shortest drive, then the
// robot listed first. A robot never hands over to itself, nor bids when the
// fleet excludes it (the coordinator's retry with other robots); a subtask
// with a carrier takes only that robot, and a reserved robot bids on no other. A receiver's
// bid waits until the hand-off place is free of the motions already
// scheduled (Fleet::free_to_stand); otherwise bids ignore the other robots'
// motions, and the schedule accounts for them. One Dijkstra per
// subtask, grown only as far as a robot could still win, bounds every
// robot's drive; only the best bids are validated.
#pragma once

#include <itplan/graph/LazySearch.hpp>
#include <itplan/search/Subtask.hpp>

#include <functional>
#include <vector>

namespace itplan::search {

struct Fleet {
  std::vector<int> type;            // per robot
  std::vector<graph::VertexId> at;  // per robot: where it will be
  std::vector<double> free_at;      // per robot: from when
  std::vector<double> speed;        // per robot: its type's speed, for the bidding heuristic
  std::vector<char> excluded;       // per robot, or empty: robots that may not bid
  // Per robot, or empty: robots that hold a payload already, which bid only
  // on the subtask that carries it on (Subtask::carrier).
  std::vector<char> reserved;
  // The earliest time from `from` on at which the robot could stand at the
  // vertex for `stay` seconds among the motions already scheduled (a hand-off
  // place another robot holds then); empty: at once.
  std::function<double(graph::VertexId v, int robot, double from, double stay)> free_to_stand;
};

struct AuctionOutcome {
  bool staffed = true;
  int unstaffed = -1;   // the first subtask no robot could reach
  double finish = 0.0;  // the winning bids' estimate of the dropoff, ignoring the other robots' motions
  long searches = 0;
};

// Assigns a robot to every subtask and moves `fleet.at` along; leaves
// `fleet` unchanged when some subtask cannot be staffed. The payload is
// picked up no earlier than `release`.
AuctionOutcome run_auction(graph::Roadmap& roadmap, std::vector<Subtask>& subtasks, Fleet& fleet,
                           graph::EdgeValidator& validator, graph::SearchAlgorithm algorithm,
                           const core::StopCondition& stop = {}, double release = 0.0);

}  // namespace itplan::search
