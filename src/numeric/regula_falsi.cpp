#include "sailcone/numeric/regula_falsi.hpp"

#include <cmath>

namespace sailcone::numeric {

std::optional<double> regula_falsi(const std::function<std::optional<double>(double)>& f, double lo, double hi,
                                   double f_lo, double f_hi, const RegulaFalsiOptions& options) {
  const double width = std::abs(hi - lo);
  double x = hi;
  int kept = 0;  // -1: lo was replaced last, +1: hi was
  for (int it = 0; it < options.max_evaluations && std::abs(hi - lo) > options.tolerance * width; ++it) {
    x = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    if (!((x > lo && x < hi) || (x < lo && x > hi))) x = 0.5 * (lo + hi);
    const std::optional<double> fx = f(x);
    if (!fx || !std::isfinite(*fx)) return std::nullopt;
    if (*fx == 0.0) return x;
    if ((*fx > 0.0) == (f_lo > 0.0)) {
      lo = x;
      f_lo = *fx;
      if (kept == -1) f_hi *= 0.5;
      kept = -1;
    } else {
      hi = x;
      f_hi = *fx;
      if (kept == 1) f_lo *= 0.5;
      kept = 1;
    }
  }
  return x;
}

}  // namespace sailcone::numeric
