#include "sailcone/trade/torque_profile.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <tuple>

#include "sailcone/model/coefficients.hpp"

namespace sailcone::trade {

namespace {

TorqueSample sample(const model::Design& base, double altitude) {
  model::Design d = base;
  d.orbit.altitude = altitude;
  model::resolve_density(d.environment, altitude, "orbit.altitude");
  const model::Coefficients k = model::coefficients_from_design(d);
  return {altitude, k.tau_am, k.tau_sm, 3.0 * std::abs(k.tau_gm())};
}

}  // namespace

std::pair<double, double> default_profile_range(const model::Design& d) {
  // Below 150 km the craft would not stay in orbit long enough for a torque balance to matter.
  double lo = 150e3, hi = 1000e3;
  if (d.environment.atmosphere) {
    const atmosphere::AltitudeRange r = atmosphere::atmosphere_range(d.environment.atmosphere->model);
    lo = std::max(lo, r.lo);
    hi = r.hi;
  }
  return {lo, hi};
}

TorqueProfile torque_profile(const model::Design& design, double lo, double hi, std::size_t n) {
  TorqueProfile p;
  p.density_from_model = design.environment.atmosphere && !design.environment.density_explicit;
  for (std::size_t i = 0; i < n; ++i) {
    const double h = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1);
    p.samples.push_back(sample(design, h));
  }
  using Get = double (*)(const TorqueSample&);
  const std::array<std::tuple<const char*, Get, Get>, 3> pairs{{
      {"aero=solar", [](const TorqueSample& s) { return s.tau_am; }, [](const TorqueSample& s) { return s.tau_sm; }},
      {"aero=gravity_gradient", [](const TorqueSample& s) { return s.tau_am; },
       [](const TorqueSample& s) { return s.three_tau_gm; }},
      {"solar=gravity_gradient", [](const TorqueSample& s) { return s.tau_sm; },
       [](const TorqueSample& s) { return s.three_tau_gm; }},
  }};
  for (const auto& pair : pairs) {
    // Named copies, not a structured binding: clang 14 cannot capture those in a lambda.
    const char* name = std::get<0>(pair);
    const Get a = std::get<1>(pair);
    const Get b = std::get<2>(pair);
    auto f = [&](double h) {
      const TorqueSample s = sample(design, h);
      return std::log(a(s)) - std::log(b(s));
    };
    for (std::size_t i = 0; i + 1 < p.samples.size(); ++i) {
      const TorqueSample& s0 = p.samples[i];
      const TorqueSample& s1 = p.samples[i + 1];
      if (!(a(s0) > 0 && b(s0) > 0 && a(s1) > 0 && b(s1) > 0)) continue;
      double x0 = s0.altitude, x1 = s1.altitude;
      double f0 = f(x0);
      const double f1 = f(x1);
      if (f0 == 0.0) {
        p.crossovers.push_back({name, x0});
        continue;
      }
      if ((f0 < 0) == (f1 < 0) || f1 == 0.0) continue;
      for (int it = 0; it < 100 && x1 - x0 > 1e-6; ++it) {
        const double m = 0.5 * (x0 + x1);
        const double fm = f(m);
        if ((fm < 0) == (f0 < 0)) {
          x0 = m;
          f0 = fm;
        } else {
          x1 = m;
        }
      }
      p.crossovers.push_back({name, 0.5 * (x0 + x1)});
    }
  }
  std::sort(p.crossovers.begin(), p.crossovers.end(),
            [](const Crossover& x, const Crossover& y) { return x.altitude < y.altitude; });
  return p;
}

}  // namespace sailcone::trade
