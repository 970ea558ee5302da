// RKF78 with dopri5 over the steps that cross a kink (internal/hybrid_integration), on a
// right-hand side with a kink in the state and an exact solution: the bilinear oscillator
// x' = v, v' = -x for x > 0 and -4x for x < 0 (the force continuous at x = 0, its derivative
// not, as the torques' |n.v| are). From (0, 1): x = sin t for a half period pi, then
// x = -sin(2 (t - pi)) / 2 for pi / 2; the period is 3 pi / 2.
#include "sailcone/internal/hybrid_integration.hpp"

#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "sailcone/constants.hpp"

namespace sailcone::internal {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 2>;
constexpr double pi_hi = constants::pi;

State bilinear_exact(double t) {
  const double p = std::fmod(t, 1.5 * pi_hi);
  if (p < pi_hi) return {std::sin(p), std::cos(p)};
  return {-0.5 * std::sin(2.0 * (p - pi_hi)), -std::cos(2.0 * (p - pi_hi))};
}

struct Bilinear {
  long* calls;
  void operator()(const State& s, State& ds, double) const {
    ++*calls;
    ds = {s[1], s[0] > 0.0 ? -s[0] : -4.0 * s[0]};
  }
};

double error_of(const State& x, double t) {
  const State w = bilinear_exact(t);
  return std::abs(x[0] - w[0]) + std::abs(x[1] - w[1]);
}

using Smooth = odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<State>>;
using Robust = odeint::controlled_runge_kutta<odeint::runge_kutta_dopri5<State>>;
constexpr double atol = 1e-12, rtol = 1e-10;
const auto robust_stepper = [] { return Robust(Robust::error_checker_type(atol, rtol)); };
const auto side_of_kink = [](const State& s, double) { return s[0] > 0.0 ? 1u : 0u; };

TEST(HybridIntegration, StepsAcrossKinksInTheStateMeetTheTolerance) {
  const double t1 = 20.0;  // 13 kinks
  long calls = 0;
  State x{0.0, 1.0};
  Smooth smooth(Smooth::error_checker_type(atol, rtol));
  double dt = 0.1;
  integrate_hybrid(smooth, robust_stepper, side_of_kink, Bilinear{&calls}, x, 0.0, t1, dt);
  // Measured 1.5e-8, as dopri5 alone (1.7e-8, in twice the evaluations).
  EXPECT_LT(error_of(x, t1), 1e-7);
  EXPECT_GT(dt, 0.0);
  // The check has teeth: RKF78 alone steps across the kinks with an error it does not see
  // (measured 4.6e-5).
  State y{0.0, 1.0};
  long plain = 0;
  odeint::integrate_adaptive(Smooth(Smooth::error_checker_type(atol, rtol)), Bilinear{&plain}, y, 0.0, t1, 0.1);
  EXPECT_GT(error_of(y, t1), 1e-6);
}

TEST(HybridIntegration, CarriesTheStepFromPieceToPiece) {
  // The same interval in ten pieces, the step carried: the same accuracy, and the pieces do
  // not each start again from the short first step.
  long whole = 0, cut = 0;
  State x{0.0, 1.0}, y{0.0, 1.0};
  Smooth a(Smooth::error_checker_type(atol, rtol)), b(Smooth::error_checker_type(atol, rtol));
  double dt = 1e-4;
  integrate_hybrid(a, robust_stepper, side_of_kink, Bilinear{&whole}, x, 0.0, 20.0, dt);
  dt = 1e-4;
  for (int i = 0; i < 10; ++i) {
    integrate_hybrid(b, robust_stepper, side_of_kink, Bilinear{&cut}, y, 2.0 * i, 2.0 * (i + 1), dt);
  }
  EXPECT_LT(error_of(y, 20.0), 1e-7);
  EXPECT_LT(cut, whole + 10 * 13 * 3);
}

}  // namespace
}  // namespace sailcone::internal
