#include "GeosInterrupt.hpp"

#include <geos_c.h>

#include <mutex>

namespace itplan::maps::map {
namespace {

// The callback is one for the whole process; which stop applies is the
// calling thread's, so imports on several threads stop each on its own.
thread_local const core::StopCondition* t_stop = nullptr;
GEOSInterruptCallback* g_chained = nullptr;  // a callback registered before ours (an embedding program's)

void check_for_stop() {
  if (g_chained) g_chained();
  if (t_stop && t_stop->expired()) GEOS_interruptRequest();
}

}  // namespace

GeosStopWatch::GeosStopWatch(const core::StopCondition& stop) : previous_(t_stop) {
  static std::once_flag once;
  std::call_once(once, [] { g_chained = GEOS_interruptRegisterCallback(&check_for_stop); });
  t_stop = &stop;
}

GeosStopWatch::~GeosStopWatch() { t_stop = previous_; }

}  // namespace itplan::maps::map
