#include "sailcone/astro/orbit.hpp"

#include <cmath>

namespace sailcone::astro {

double eccentric_anomaly(double m, double e) {
  if (e == 0.0) return m;
  // Start at M + e sin M (good for e < 0.5) and polish; Newton converges quadratically here.
  double big_e = m + e * std::sin(m);
  for (int i = 0; i < 30; ++i) {
    const double f = big_e - e * std::sin(big_e) - m;
    const double step = f / (1.0 - e * std::cos(big_e));
    big_e -= step;
    if (std::abs(step) <= 1e-15 * (1.0 + std::abs(big_e))) break;
  }
  return big_e;
}

}  // namespace sailcone::astro
