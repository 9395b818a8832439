// A seeded random number generator whose output is the same on every platform
// and standard library (std:: distributions are implementation-defined).
// xoshiro256** (Blackman and Vigna, 2018), seeded through splitmix64.
// Paper: Sections IV-A and IV-C (the random samples of the PRMs), made reproducible.
#pragma once

#include <cstdint>

namespace itplan::geometry {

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

// An independent seed for one stream of a seeded computation (a layer's PRM,
// a template, a task's samples), so that adding one does not shift the others.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream);

}  // namespace itplan::geometry
