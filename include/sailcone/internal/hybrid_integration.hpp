// sailcone — adaptive integration of a right-hand side with kinks that depend on the state (the
// torques' |n.v|, |n.s| and |n.n_o|: docs/corrections.md §11): Runge-Kutta-Fehlberg 7(8)
// (Boost.Odeint) with error control where the right-hand side is smooth, and Dormand-Prince
// 5(4) over each step that crosses a kink. RKF78's error estimate reads four of its thirteen
// stages (41/840 (k1 + k11 - k12 - k13)): a kink or a jump between those stages goes unseen and
// the step is accepted with an error far above the tolerance (3.4e-6 where 1e-10 was asked on
// a path across the three kinks and the shadow). Dopri5's estimate reads every stage and
// rejects such a step. Jumps and kinks in time are cut out beforehand (model/time_breaks); a
// kink in the state is seen as a change of `sides` over an accepted step, which is then taken
// again by dopri5 from its start (a graze inside one step and back is not seen).
#pragma once

#include <algorithm>
#include <cmath>

// GCC 12 reports a false -Wmaybe-uninitialized inside odeint's RKF78 (its stage arrays are
// copied before their first write when a controlled stepper is built); it is odeint's code.
#pragma GCC diagnostic push
#if !defined(__clang__)  // a GCC-only warning: clang would warn of an unknown option
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <boost/numeric/odeint.hpp>
#pragma GCC diagnostic pop

namespace sailcone::internal {

/// integrate_hybrid's default `stop`: never.
struct NeverStop {
  bool operator()(double) const { return false; }
};

/// Integrates `rhs` from t0 to t1 with the controlled RKF78 stepper `smooth`, and each step over
/// which `sides(x, t)` (one bit per kink: the side of it the state is on) changes again with
/// a fresh controlled dopri5 from `robust()` (FSAL: it must not carry a derivative across the
/// kink). `dt` is the first step tried, and on return the next one suggested, so that an
/// interval cut into pieces carries it from one to the next. After 500 rejected steps in a
/// row (odeint's own bound) dopri5 takes the rest. `stop(t)`, asked after each step, ends the
/// integration early at the t it was asked with. Returns the time reached (t1 unless stopped).
template <class Smooth, class MakeRobust, class Sides, class State, class Rhs, class Stop = NeverStop>
double integrate_hybrid(Smooth& smooth, const MakeRobust& robust, const Sides& sides, const Rhs& rhs, State& x,
                        double t0, double t1, double& dt, const Stop& stop = Stop{}) {
  namespace odeint = boost::numeric::odeint;
  double u = t0;
  unsigned at = sides(x, u);
  int failures = 0;
  State next;
  while (t1 - u > 1e-14 * (1.0 + std::abs(t1))) {
    const double uncapped = dt;
    dt = std::min(dt, t1 - u);
    double t = u;
    const bool last = dt >= t1 - u;
    if (smooth.try_step(rhs, x, t, next, dt) == odeint::fail) {
      if (++failures > 500) break;
      continue;
    }
    failures = 0;
    // A step cut short by the end of the piece says little of the next piece's: keep the longer.
    if (last) dt = std::max(dt, uncapped);
    const double reached = last ? t1 : t;
    const unsigned now = sides(next, reached);
    if (now != at) {
      auto r = robust();
      odeint::integrate_adaptive(r, rhs, x, u, reached, (reached - u) / 8.0);
      at = sides(x, reached);
    } else {
      x = next;
    }
    u = reached;
    if (stop(u)) return u;
  }
  if (t1 - u > 1e-14 * (1.0 + std::abs(t1))) {
    auto r = robust();
    odeint::integrate_adaptive(r, rhs, x, u, t1, (t1 - u) / 64.0);
  }
  return t1;
}

}  // namespace sailcone::internal
