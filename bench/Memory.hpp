// The process's resident memory now, for benchmarks that follow it as they
// go (peak memory is getrusage's ru_maxrss).
#pragma once

#include <unistd.h>

#include <fstream>

namespace itplan::bench {

inline double resident_mib() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

}  // namespace itplan::bench
