#include "sailcone/numeric/lyapunov_exponent.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "sailcone/exceptions.hpp"

namespace sailcone::numeric {

void LyapunovOptions::validate() const {
  if (!(separation > 0.0) || !std::isfinite(separation) || separation > 1e-2) {
    throw input_error(fmt::format("'separation' must be in (0, 1e-2], got {}", separation));
  }
  if (intervals < 2 || intervals > 1000000) {
    throw input_error(fmt::format("'intervals' must be in [2, 1000000], got {}", intervals));
  }
}

LyapunovEstimate largest_lyapunov_exponent(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& flow,
                                           const Eigen::VectorXd& x0, const LyapunovOptions& options,
                                           const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& project) {
  options.validate();
  const double d0 = options.separation;
  Eigen::VectorXd x = x0;
  // The first direction: all components alike (any direction with a component along the most
  // unstable one converges to it).
  Eigen::VectorXd y = x + Eigen::VectorXd::Constant(x.size(), d0 / std::sqrt(static_cast<double>(x.size())));
  if (project) y = project(y);
  LyapunovEstimate e;
  e.running.reserve(static_cast<std::size_t>(options.intervals));
  double sum = 0.0;
  double first_half = 0.0;
  const int half = options.intervals / 2;
  for (int i = 0; i < options.intervals; ++i) {
    const double start = (y - x).norm();
    x = flow(x);
    y = flow(y);
    const double d = (y - x).norm();
    if (!std::isfinite(d) || d == 0.0 || start == 0.0) {
      throw std::runtime_error(
          fmt::format("largest_lyapunov_exponent: the companion's distance became {} after "
                      "interval {}",
                      d, i + 1));
    }
    sum += std::log(d / start);
    if (i + 1 == half) first_half = sum / half;
    e.running.push_back(sum / (i + 1));
    y = x + (y - x) * (d0 / d);
    if (project) y = project(y);
  }
  e.exponent = sum / options.intervals;
  e.exponent_first_half = first_half;
  e.end_state = x;
  return e;
}

}  // namespace sailcone::numeric
