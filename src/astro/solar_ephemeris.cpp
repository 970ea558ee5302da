#include "sailcone/astro/solar_ephemeris.hpp"

#include <cmath>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "sailcone/astro/calendar.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"

namespace sailcone::astro {

double mean_sun_longitude_deg(double jd) {
  return std::fmod(280.460 + 0.9856474 * (jd - j2000), 360.0);
}

SunPosition sun_position(double jd, std::string_view key) {
  if (!(jd >= ephemeris_first_jd && jd <= ephemeris_last_jd)) {
    throw input_error(fmt::format("{}: the solar ephemeris holds from 1950-01-01 to 2050-01-01 (JD {} to {}), got {}",
                                  key, ephemeris_first_jd, ephemeris_last_jd,
                                  std::isfinite(jd) && std::abs(jd) < 1e9
                                      ? fmt::format("{} (JD {})", iso8601_utc(jd), jd)
                                      : fmt::format("JD {}", jd)));
  }
  constexpr double d = constants::rad_per_deg;
  const double n = jd - j2000;
  const double L = mean_sun_longitude_deg(jd);
  const double g = std::fmod(357.528 + 0.9856003 * n, 360.0) * d;
  const double lambda = (L + 1.915 * std::sin(g) + 0.020 * std::sin(2.0 * g)) * d;
  const double eps = (23.439 - 4e-7 * n) * d;
  SunPosition p;
  p.s_ECI = {std::cos(lambda), std::cos(eps) * std::sin(lambda), std::sin(eps) * std::sin(lambda)};
  p.right_ascension = std::atan2(p.s_ECI.y(), p.s_ECI.x());
  if (p.right_ascension < 0.0) p.right_ascension += 2.0 * constants::pi;
  p.declination = std::asin(p.s_ECI.z());
  p.distance = 1.00014 - 0.01671 * std::cos(g) - 0.00014 * std::cos(2.0 * g);
  return p;
}

}  // namespace sailcone::astro
