// Runs independent pieces of work on several threads. Each piece writes only
// its own slots and the caller merges in index order, so results never depend
// on the number of threads; an exception in any piece (a time limit) is
// rethrown in the caller after every thread has stopped.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace itplan::graph {

// The number of threads roadmap construction uses when not told: every core.
inline unsigned default_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

// Calls f(begin, end) on contiguous ranges covering [0, n), on up to
// `threads` threads; ranges below `grain` items run on the calling thread,
// where starting a thread would cost more than it saves.
template <class F>
void parallel_ranges(std::size_t n, unsigned threads, std::size_t grain, F&& f) {
  const std::size_t pieces = std::min<std::size_t>(std::max(1u, threads), std::max<std::size_t>(1, n / grain));
  if (pieces <= 1) {
    f(std::size_t{0}, n);
    return;
  }
  std::vector<std::exception_ptr> errors(pieces);
  std::vector<std::thread> workers;
  workers.reserve(pieces - 1);
  auto run = [&](std::size_t piece) {
    try {
      f(n * piece / pieces, n * (piece + 1) / pieces);
    } catch (...) {
      errors[piece] = std::current_exception();
    }
  };
  for (std::size_t piece = 1; piece < pieces; ++piece) workers.emplace_back(run, piece);
  run(0);
  for (auto& w : workers) w.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace itplan::graph
