// Geodesy the map tests check GDAL and PROJ against, computed here.
#pragma once

#include <cmath>
#include <numbers>

namespace itplan::test {

// UTM northing on a zone's central meridian: 0.9996 times the WGS84 meridian
// arc (the classical series, millimetre-accurate), independent of PROJ.
inline double utm_northing_on_central_meridian(double latitude_degrees) {
  const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f), e4 = e2 * e2, e6 = e4 * e2;
  const double p = latitude_degrees * std::numbers::pi / 180;
  const double m = a * ((1 - e2 / 4 - 3 * e4 / 64 - 5 * e6 / 256) * p -
                        (3 * e2 / 8 + 3 * e4 / 32 + 45 * e6 / 1024) * std::sin(2 * p) +
                        (15 * e4 / 256 + 45 * e6 / 1024) * std::sin(4 * p) - (35 * e6 / 3072) * std::sin(6 * p));
  return 0.9996 * m;
}

}  // namespace itplan::test
