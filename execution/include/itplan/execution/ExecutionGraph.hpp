// The execution graph of a schedule (docs/formats.md section 11; the action
// dependency graph of Hoenig et al. 2019, for continuous time): each robot's
// trajectory cut into steps, and which step of which robot must have
// finished before another may begin. Executing every step only once all it
// depends on have finished, and none before its planned start, is
// collision-free and deadlock-free under any delays.
//
// Why it is safe. The schedule keeps every two robots more than the pair
// margin (s_a + s_b) h / 2 apart at every time k h of its grid
// (schedule/Reservations.hpp). Sample each trajectory at those times; call
// (k, l) a conflict of robots A and B when A's pose at k h and B's at l h are
// no more than the margin apart. A robot whose planned time is within h / 2
// of k h is within s h / 2 of its sample, so two robots whose nearest
// samples are no conflict cannot touch. The schedule has no conflict (k, k).
// For every k, let F(k) be the latest l < k in conflict with A's sample k:
// A may pass planned time (k - 1/2) h only once B has reached (F(k) + 1/2) h.
// Then whatever the delays, the two are never at a conflict. Every wait
// points to a planned time no later than the waiting robot's own, so the
// robot furthest behind in planned time can always go on: no deadlock. A
// hand-off's two robots meet: neither begins it before the other has
// arrived, and neither leaves before the other has done it.
//
// The conflicts of two robots in one place (runs of samples no more than
// half a second apart) form a crossing; the staircase is built within each,
// so that its order may be turned round alone (Executor.hpp, `reorder`).
//
// Built with a spatial hash of the samples, a chunk of them at a time, and
// only the conflicts that raise F (the staircase) become dependencies; a
// robot following another would wait at every sample, so a wait stands in
// for the staircase's next ones over half a second of planned time (as
// long as what it waits for still comes before it in the plan).
// Not in the paper: executing its schedules when robots do not keep time.
#pragma once

#include <itplan/schedule/Reservations.hpp>
#include <itplan/schedule/Schedule.hpp>

#include <cstddef>
#include <memory>
#include <vector>

namespace itplan::execution {

enum class StepKind { move, stand, handoff };
const char* to_string(StepKind kind);

// A piece of a robot's trajectory between two cuts, at its planned times.
struct Step {
  double start = 0.0, end = 0.0;
  StepKind kind = StepKind::stand;
  int event = -1;  // hand-off steps, and the step leaving an instant hand-off: the schedule event
};

enum class DependencyKind { space, handoff };
const char* to_string(DependencyKind kind);

struct StepRef {
  int robot = -1, step = -1;
  friend bool operator==(const StepRef&, const StepRef&) = default;
};

// `step` may begin only once `after` has finished.
struct Dependency {
  StepRef step, after;
  DependencyKind kind = DependencyKind::space;
  friend bool operator==(const Dependency&, const Dependency&) = default;
};

// Where two robots pass the same place: `second` follows `first` there in
// the plan, by the space dependencies `keep`. The order may be turned
// round by dropping them for the one dependency `turn`: first's step
// before it reaches the place waits until second has left it all, so every
// conflict of the place is kept apart the other way. Only crossings that
// can be turned are listed, each with dependencies no other one shares.
struct Crossing {
  int first = -1, second = -1;    // robots
  std::vector<std::size_t> keep;  // indices into ExecutionGraph::dependencies, second's steps after first's
  Dependency turn;                // first's step after second's
};

struct ExecutionGraphStats {
  long samples = 0;         // robot poses sampled (a standing run counts once)
  long sample_pairs = 0;    // pairs of samples whose distance was computed
  long conflicts = 0;       // of them in conflict, A's later than B's
  long plan_conflicts = 0;  // conflicts at one time: the schedule itself is not clear there (0 for ours)
};

struct ExecutionGraph {
  double time_step = 0.0;                 // h, the schedule's grid
  std::vector<std::vector<Step>> robots;  // per robot, in time order, from 0 to its last planned time
  std::vector<Dependency> dependencies;   // by step, then by what it waits for
  std::vector<Crossing> crossings;        // by second, then first, then the first keep dependency
  ExecutionGraphStats stats;

  std::size_t step_count() const;
  // The robot's step that begins (ends) at planned time t; -1 if none does.
  int step_starting_at(int robot, double t) const;
  int step_ending_at(int robot, double t) const;
};

// What a graph found between robots, kept for the next graph of a schedule
// most of whose trajectories are the same (a session's, fault after fault):
// a robot whose trajectory is as last seen keeps its samples, and a pair of
// such robots what was found between them; only pairs with a robot that
// changed are compared again. The graph is then the one built without it.
// A trajectory that lost points at its front and is the same from its new
// first point on (a session moves out what has happened) is no change: it
// is sampled again, and its pairs keep what they found but the meetings
// that lie before the fronts. That graph orders every conflict from the
// fronts on as a fresh one does, by staircases that began earlier, so its
// waits may differ by a merge window (kMergeSeconds); what lies before
// the fronts is the past, which no fault executed from after it changes.
class ExecutionGraphCache {
 public:
  ExecutionGraphCache();
  ~ExecutionGraphCache();
  ExecutionGraphCache(ExecutionGraphCache&&) noexcept;
  ExecutionGraphCache& operator=(ExecutionGraphCache&&) noexcept;
  // Robots whose samples the last graph took from the cache.
  std::size_t reused() const;

  struct State;  // SpaceConflicts.cpp
  State* state() { return state_.get(); }

 private:
  std::unique_ptr<State> state_;
};

// The graph of `schedule`, whose robots move as `movers` say, checked on a
// grid of `time_step` (schedule_time_step of the same movers and resolution);
// with a cache, from what it kept of the last graph built with it.
ExecutionGraph execution_graph(const schedule::Schedule& schedule, const std::vector<schedule::Mover>& movers,
                               double time_step, ExecutionGraphCache* cache = nullptr);

}  // namespace itplan::execution
