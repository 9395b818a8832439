// A seeded random number generator whose output is the same on every platform
// and standard library (std:: distributions are implementation-defined).
// xoshiro256** (Blackman and Vigna, 2018), seeded through splitmix64.
// Paper: Sections IV-A and IV-C (the random samples of the PRMs), made reproducible.
#pragma once

#include <cstdint>

namespace itplan::core {

class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  std::uint64_t next();
  // Uniform in [0, 1), from the top 53 bits.
  double uniform01();
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  // Uniform integer in [0, n), n > 0, without modulo bias.
  std::uint64_t below(std::uint64_t n);

 private:
  std::uint64_t s_[4];
};

// The random streams of one seeded run, named in this one place: each draws
// from its own seed, so that adding one does not shift the others, and two
// modules that must draw the same numbers (placement builds the templates as
// the planner does) name the same stream. Indexed streams take an index (the
// agent type, template or task) below the next stream's base.
enum class SeedStream : std::uint64_t {
  layer_samples = 1000,     // + agent type: the samples of its PRM layer
  template_build = 2000,    // + template: Alg. 1's PRMs
  task_poses = 5000,        // + task: the poses of its task nodes
  sampled_tasks = 7000,     // placement: random task pairs to place for
  random_stations = 7100,   // placement: the random-stations reference
  judging = 7200,           // + k: placement: further roadmap seeds that judge close candidates
  path_smoothing = 8000,    // + task: the random shortcuts of its subtasks' paths
  arrivals = 9000,          // a simulated stream of payloads (itplan simulate --rate)
  execution_delays = 9100,  // + robot: when its stops come while it drives and how long they last (itplan execute)
};

// The seed of stream `stream` (+ `index`) of a run seeded with `seed`.
std::uint64_t derive_seed(std::uint64_t seed, SeedStream stream, std::uint64_t index = 0);

}  // namespace itplan::core
