#include "sailcone/astro/sidereal_time.hpp"

#include <cmath>

#include "sailcone/astro/calendar.hpp"
#include "sailcone/constants.hpp"

namespace sailcone::astro {

double greenwich_mean_sidereal_angle(double jd) {
  const double x = (280.46061837 + 360.98564736629 * (jd - j2000)) * constants::rad_per_deg;
  const double r = std::fmod(x, 2.0 * constants::pi);
  return r < 0.0 ? r + 2.0 * constants::pi : r;
}

}  // namespace sailcone::astro
