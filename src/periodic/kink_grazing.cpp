#include "sailcone/periodic/kink_grazing.hpp"

#include <cmath>

namespace sailcone::periodic {

namespace {

/// The parabola's vertex through (i - 1, i, i + 1) of a periodic sequence, or f_i when a
/// neighbour is missing or the three are not curved the extreme's way.
double refined(const std::vector<double>& f, std::size_t i, bool minimum) {
  const std::size_t n = f.size();
  if (n < 3) return f[i];
  const double a = f[(i + n - 1) % n], b = f[i], c = f[(i + 1) % n];
  const double curvature = a - 2.0 * b + c;
  if (!std::isfinite(a) || !std::isfinite(c) || (minimum ? curvature <= 0.0 : curvature >= 0.0)) return b;
  const double vertex = b - (c - a) * (c - a) / (8.0 * curvature);
  return minimum ? std::min(vertex, b) : std::max(vertex, b);
}

}  // namespace

KinkExtremes kink_extremes(const ForcedSystem& system, const std::vector<ResponseSample>& samples) {
  KinkExtremes out;
  if (samples.empty()) return out;
  const double w_o = system.coefficients().orbit_rate;
  std::vector<double> f[3];
  for (const ResponseSample& s : samples) {
    const Eigen::Vector3d k = system.kink_functions(w_o * s.t, s.n_L);
    for (int j = 0; j < 3; ++j) f[j].push_back(k(j));
  }
  for (int j = 0; j < 3; ++j) {
    std::size_t lo = samples.size(), hi = samples.size();
    for (std::size_t i = 0; i < f[j].size(); ++i) {
      if (!std::isfinite(f[j][i])) continue;
      if (lo == samples.size() || f[j][i] < f[j][lo]) lo = i;
      if (hi == samples.size() || f[j][i] > f[j][hi]) hi = i;
    }
    if (lo == samples.size()) continue;
    out.min(j) = refined(f[j], lo, true);
    out.max(j) = refined(f[j], hi, false);
  }
  return out;
}

const char* kink_name(int k) {
  return k == 0 ? "aerodynamic" : k == 1 ? "solar" : "potential";
}

const char* kink_function_name(int k) {
  return k == 0 ? "n.v" : k == 1 ? "n.s" : "n.n_o";
}

std::optional<NearestKink> nearest_kink(const KinkExtremes& e, double tolerance) {
  std::optional<NearestKink> best;
  for (int k = 0; k < 3; ++k) {
    for (const bool at_min : {true, false}) {
      const double v = at_min ? e.min(k) : e.max(k);
      if (!std::isfinite(v) || std::abs(v) > tolerance) continue;
      if (!best || std::abs(v) < std::abs(best->value)) best = NearestKink{k, at_min, v};
    }
  }
  return best;
}

}  // namespace sailcone::periodic
