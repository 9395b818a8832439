// GEOS (under GDAL's make-valid, intersection and simplification) runs
// without a bound on a hostile ring: n self-crossings cost about n^2. GEOS
// asks a callback, every so often inside its loops, whether to stop; while a
// StopWatch lives, that callback stops work on its thread once the stop
// condition fires, and the GDAL call returns null. Internal to io.
#pragma once

#include <itplan/core/StopCondition.hpp>

namespace itplan::maps::map {

class GeosStopWatch {
 public:
  explicit GeosStopWatch(const core::StopCondition& stop);
  ~GeosStopWatch();
  GeosStopWatch(const GeosStopWatch&) = delete;
  GeosStopWatch& operator=(const GeosStopWatch&) = delete;

 private:
  const core::StopCondition* previous_;
};

}  // namespace itplan::maps::map
