// What moved between versions of the service's plan (GET /changes?since=V,
// docs/formats.md section 11): per version, the tasks whose promise (status,
// pickup, delivery) changed, with what it was before, and the robots whose
// trajectories changed. A client that holds version V follows the diffs
// instead of fetching the whole plan; what is older than the versions kept
// is answered "reload".
#pragma once

#include <itplan/planner/PlanResult.hpp>

#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace itplan::service {

// A task's promise as a plan states it.
struct Promise {
  std::string status;    // planner::to_string of the task's status
  double pickup = -1.0;  // -1: none scheduled
  double delivered = -1.0;
  bool operator==(const Promise&) const = default;
};

// Each task's promise in `plan` (by task index).
std::vector<Promise> promises_of(const planner::PlanResult& plan);

// The robots (by index) whose trajectories differ between the two plans.
std::vector<int> robots_changed(const planner::PlanResult& before, const planner::PlanResult& after);

class PlanChanges {
 public:
  // Keeps the changes of the latest `kept` versions that changed something.
  explicit PlanChanges(std::size_t kept = 4096) : kept_(kept) {}

  // Version `version` (one more than the last recorded) has these promises
  // and these robots changed since the version before.
  void record(long version, std::vector<Promise> promises, std::vector<int> robots);
  // Version `version` changed nothing (a report of a robot on time).
  void record_same(long version) { version_ = version; }

  struct Since {
    bool reload = false;  // `since` is older than what is kept: fetch the whole plan
    // Tasks whose promise changed after `since`, each with its promise at
    // `since` (none for a task added since).
    std::vector<std::pair<int, std::optional<Promise>>> tasks;
    std::vector<int> robots;  // robots changed after `since`, ascending
  };
  // What changed after version `since` (at most the last recorded).
  Since since(long since) const;
  // The tasks whose promise the latest version changed, with what it was.
  std::vector<std::pair<int, std::optional<Promise>>> latest() const;
  long version() const { return version_; }
  const std::vector<Promise>& promises() const { return promises_; }

 private:
  struct Change {
    long version = 0;
    std::vector<std::pair<int, std::optional<Promise>>> was;  // tasks changed, with their promise before
    std::vector<int> robots;
  };
  std::size_t kept_;
  long version_ = 0;
  std::vector<Promise> promises_;  // as of version_
  std::deque<Change> changes_;     // the latest kept_ that changed something, oldest first
  long known_from_ = 0;            // every change after this version is kept
};

}  // namespace itplan::service
