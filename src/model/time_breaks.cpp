#include "sailcone/model/time_breaks.hpp"

#include <algorithm>
#include <cmath>

#include "sailcone/constants.hpp"

namespace sailcone::model {

TimeBreaks::TimeBreaks(const OrbitMotion& o, const Eigen::Vector3d& sun_A, double mean_motion)
    : orbit_(o), sun_A_(sun_A), mean_motion_(mean_motion) {
  if (orbit_.shadow) find_light_switches();
  breaks_ = light_switches_;
  if (profile_varies()) {
    // OrbitDensityProfile::at: the samples at M = 2 pi k / n, and u is M.
    const std::size_t n = orbit_.density_profile->log_density.size();
    for (std::size_t k = 0; k < n; ++k) {
      breaks_.push_back(2.0 * constants::pi * static_cast<double>(k) / static_cast<double>(n));
    }
    std::sort(breaks_.begin(), breaks_.end());
  }
}

bool TimeBreaks::profile_varies() const {
  return orbit_.density_profile && orbit_.density_variation != 0.0 && orbit_.reference_density > 0.0;
}

bool TimeBreaks::smooth_between() const {
  return profile_varies() || !(orbit_.eccentric() && orbit_.atmosphere && orbit_.reference_density > 0.0);
}

bool TimeBreaks::shadowed(double u) const {
  const OrbitPoint p = orbit_point(orbit_, u, mean_motion_);
  return in_shadow(orbit_, p, sun_L(sun_A_, p.latitude_argument));
}

void TimeBreaks::find_light_switches() {
  constexpr double two_pi = 2.0 * constants::pi;
  // The switch between lo (on `from`'s side) and hi, narrowed to adjacent doubles; the side
  // of hi is the other one.
  const auto narrow = [this](double lo, double hi, bool from) {
    for (int k = 0; k < 200 && std::nextafter(lo, hi) != hi; ++k) {
      const double mid = 0.5 * (lo + hi);
      (shadowed(mid) == from ? lo : hi) = mid;
    }
    return hi;
  };
  const auto wrap = [](double u) { return u - two_pi * std::floor(u / two_pi); };
  // A cylinder shadow on the circle is the arc about the anti-sun point (r.s least, at the
  // latitude argument atan2(-s_y, -s_x)), inside the quarter orbits either side of it (where
  // r.s < 0): it is found however short it is.
  const double anti_sun = std::atan2(-sun_A_.y(), -sun_A_.x()) - orbit_.argument_of_perigee;
  if (!orbit_.eccentric()) {
    if (!shadowed(anti_sun)) return;
    light_switches_ = {wrap(narrow(anti_sun, anti_sun - constants::pi / 2.0, true)),
                       wrap(narrow(anti_sun, anti_sun + constants::pi / 2.0, true))};
    std::sort(light_switches_.begin(), light_switches_.end());
    return;
  }
  // An ellipse: the arc is still one, near the anti-sun point (in mean anomaly only roughly):
  // 720 samples and that point bracket its ends.
  std::vector<double> grid(721);
  for (int i = 0; i <= 720; ++i) grid[static_cast<std::size_t>(i)] = two_pi * i / 720.0;
  grid.push_back(wrap(anti_sun));
  std::sort(grid.begin(), grid.end());
  bool before = shadowed(grid.front());
  for (std::size_t i = 1; i < grid.size(); ++i) {
    const bool after = shadowed(grid[i]);
    if (after != before) {
      const double at = narrow(grid[i - 1], grid[i], before);
      if (at < two_pi) light_switches_.push_back(at);
    }
    before = after;
  }
}

std::vector<TimePiece> TimeBreaks::pieces(double u0, double u1) const {
  constexpr double two_pi = 2.0 * constants::pi;
  std::vector<double> cuts;
  const double margin = 1e-12 * (1.0 + std::abs(u1 - u0));
  for (const double s : breaks_) {
    for (double c = s + two_pi * std::floor((u0 - s) / two_pi); c < u1; c += two_pi) {
      if (c > u0 + margin && c < u1 - margin) cuts.push_back(c);
    }
  }
  if (cuts.empty()) return {{u0, u1, Light::geometry}};
  std::sort(cuts.begin(), cuts.end());
  const bool hold = !light_switches_.empty();
  std::vector<TimePiece> out;
  double a = u0;
  cuts.push_back(u1);
  for (const double b : cuts) {
    Light light = Light::geometry;
    if (hold) light = shadowed(0.5 * (a + b)) ? Light::shadowed : Light::lit;
    out.push_back({a, b, light});
    a = b;
  }
  return out;
}

}  // namespace sailcone::model
