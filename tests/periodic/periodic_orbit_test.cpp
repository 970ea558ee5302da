// The periodic-response engine (issue 12): Fig. 8's response found directly against the
// steady state of a long simulation by the full rigid-body simulator; at zero perturbation
// the response is the equilibrium and its Floquet multipliers are exp(lambda T) of the damped
// linearization (numeric/stability); Floquet verdicts against simulated kicks on 200 seeded
// random cases; the pole (beta = 0) and subharmonics.
#include "sailcone/periodic/periodic_orbit.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <memory>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <boost/numeric/odeint.hpp>

#include "sailcone/internal/eigen_solvers.hpp"
#include "support/sanitizer_scale.hpp"

#include "sailcone/api/simulation_run.hpp"
#include "sailcone/atmosphere/orbit_density.hpp"
#include "sailcone/config/case_config.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/internal/parallel_for.hpp"
#include "sailcone/model/potential.hpp"
#include "sailcone/model/torques.hpp"
#include "sailcone/numeric/stability.hpp"
#include "sailcone/numeric/verification.hpp"
#include "sailcone/periodic/rhs_budget.hpp"
#include "sailcone/sim/simulator.hpp"

namespace sailcone::periodic {
namespace {

double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

sim::State full_state(const sim::Plant& p, const ReducedState& z) {
  // At t = 0 (orbit angle 0) L = A, where sim::initial_state builds its states.
  const Eigen::Vector3d& n = z.n_L;
  return sim::initial_state(p, std::atan2(std::hypot(n.x(), n.y()), n.z()), std::atan2(-n.x(), n.y()), z.omega_BL_L,
                            z.omega_n);
}

struct Stats {
  double mean = 0.0, max = -1.0, min = 1e9;
};

/// A plant whose orbit has a shadow (a jump of the solar torque at two known angles) and a
/// state whose path crosses the kinks of |n.v| and |n.n_o| during the orbit.
sim::Plant kinked_plant() {
  const auto k = config::default_case().coefficients;
  sim::Plant p{k, sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse), {}, {}, {}};
  p.orbit.shadow = true;
  p.orbit.semi_major_axis = 7078e3;
  p.orbit.body_radius = 6378e3;
  p.imperfections.sun_offset = 80.0 * constants::pi / 180.0;
  p.controls.damping_gain = 3e-3;
  p.controls.potential_gain = 1e-4;
  p.controls.target_L = model::normal_from_angles(constants::pi / 2.0 - 0.05, 0.0);
  return p;
}

/// A start whose path over one orbit of kinked_plant crosses its kinks (n.v, n.s, n.n_o).
ReducedState kinked_start(const sim::Plant& p) {
  const double w_o = p.coefficients.orbit_rate;
  ReducedState z{model::normal_from_angles(1.0, constants::pi / 2.0 + 0.02), Eigen::Vector3d(0.3, 0.0, 0.2) * w_o,
                 0.5 * w_o};
  z.omega_BL_L -= z.n_L.dot(z.omega_BL_L) * z.n_L;
  return z;
}

/// The reference: dopri5 alone over one orbit at 1e-13, jumps and kinks stepped across under
/// its own error control (which sees them: its steps shrink there); `kink_changes` counts the
/// changes of kink_sides between its steps. Normalized as from_vector does.
Vector7 tight_reference(const ForcedSystem& sys, const ReducedState& z, int& kink_changes) {
  using Plain7 = std::array<double, 7>;
  Plain7 x{};
  Eigen::Map<Vector7>(x.data()) = sys.to_vector(z);
  kink_changes = 0;
  unsigned sides = sys.kink_sides(0.0, sys.to_vector(z));
  namespace odeint = boost::numeric::odeint;
  odeint::integrate_adaptive(
      odeint::make_controlled(1e-15, 1e-13, odeint::runge_kutta_dopri5<Plain7>()),
      [&](const Plain7& s, Plain7& ds, double u) {
        Eigen::Map<Vector7>(ds.data()) = sys.rate(u, Eigen::Map<const Vector7>(s.data()));
      },
      x, 0.0, 2.0 * constants::pi, 1e-3,
      [&](const Plain7& s, double u) {
        const unsigned now = sys.kink_sides(u, Eigen::Map<const Vector7>(s.data()));
        kink_changes += now != sides ? 1 : 0;
        sides = now;
      });
  return sys.to_vector(sys.from_vector(Eigen::Map<const Vector7>(x.data())));
}

TEST(PeriodicOrbit, APathAcrossKinksAndTheShadowIsIntegratedToItsTolerance) {
  // The shooting integrates with RKF78 where the torques are smooth, cuts at the shadow's ends,
  // and takes every step over a kink again with dopri5 (RKF78's error estimate misses a kink
  // between its stages). Without the second pass the error here is 3e-6.
  const sim::Plant p = kinked_plant();
  const ForcedSystem sys(p);
  ASSERT_EQ(sys.light_switches().size(), 2u);
  const ReducedState z = kinked_start(p);
  int changes = 0;
  const Vector7 want = tight_reference(sys, z, changes);
  ASSERT_GE(changes, 2) << "the path must cross kinks for the check to mean anything";
  const Vector7 got = sys.to_vector(propagate(sys, z, 0.0, 2.0 * constants::pi, PeriodicOptions{}));
  EXPECT_LT((got - want).lpNorm<Eigen::Infinity>(), 2e-9);
  // The variational integration carries the same state: its residual equals the plain one's.
  PeriodicOptions one;
  one.segments = 1;
  const ShootingEquations plain = shooting_equations(sys, {z}, one, false);
  const ShootingEquations full = shooting_equations(sys, {z}, one, true);
  ASSERT_TRUE(plain.finite && full.finite);
  EXPECT_LT((plain.residual - full.residual).lpNorm<Eigen::Infinity>(), 2e-9);
}

TEST(PeriodicOrbit, APathThroughADensityTablesKinksIsIntegratedToItsTolerance) {
  // An NRLMSISE-00 profile is linear in ln(rho) between its samples: a kink of the drag torque
  // at each sample angle, which the shooting cuts at (time_breaks) so that RKF78 steps only
  // where the torque is smooth. Here a coarse profile (12 samples, the density varying 3x
  // around the orbit) on the kinked plant. Without the cuts the error here is 8e-7.
  sim::Plant p = kinked_plant();
  auto profile = std::make_shared<atmosphere::OrbitDensityProfile>();
  for (int k = 0; k < 12; ++k) profile->log_density.push_back(std::log(1e-13) + 0.55 * std::sin(0.9 * k));
  p.orbit.density_profile = profile;
  p.orbit.reference_density = 1e-13;
  const ForcedSystem sys(p);
  ASSERT_TRUE(sys.smooth_in_time());
  ASSERT_EQ(sys.time_breaks().size(), 14u);  // 12 samples and the shadow's two ends
  const ReducedState z = kinked_start(p);
  int changes = 0;
  const Vector7 want = tight_reference(sys, z, changes);
  const Vector7 got = sys.to_vector(propagate(sys, z, 0.0, 2.0 * constants::pi, PeriodicOptions{}));
  EXPECT_LT((got - want).lpNorm<Eigen::Infinity>(), 2e-9);
}

TEST(PeriodicOrbit, Fig8ResponseIsTheSteadyStateOfALongSimulation) {
  // Sec. V.D, Fig. 8: "pointing error offset about 4 deg, orbit-periodic ripple below 2 deg".
  const auto spec = config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) +
                                                 "/analysis/fig8-robust-sun-offset-spin-error.json");
  const ForcedSystem sys(spec.plant);
  const double spin = spec.plant.controls.spin_setpoint;
  // Newton from the unperturbed target (III.A.2 at beta = 0.524 rad, Fig. 7), straight at the
  // full 40 deg offset and 50 % spin error.
  const PeriodicOrbit o = refine_periodic_orbit(sys, {{spec.plant.controls.target_L, Eigen::Vector3d::Zero(), spin}});
  ASSERT_TRUE(o.converged()) << termination_text(o.termination);
  EXPECT_LT(o.newton_residual, 1e-11);
  EXPECT_EQ(o.verdict, equilibria::Verdict::stable);
  EXPECT_EQ(o.multipliers.size(), 5u);  // spin controlled: omega_n is a state
  EXPECT_TRUE(o.trivial.empty());
  EXPECT_LT(o.max_multiplier_modulus, 0.6);
  const auto samples = sample_response(sys, o, spec.metrics.reference_L);
  Stats p;
  for (const auto& s : samples) {
    p.mean += s.pointing_error / samples.size();
    p.max = std::max(p.max, s.pointing_error);
    p.min = std::min(p.min, s.pointing_error);
  }
  // The long simulation (full rigid body, quaternion and body rates): its 60th orbit.
  auto long_run = spec;
  long_run.integration.duration_orbits = 60.0;
  long_run.integration.samples_per_orbit = static_cast<double>(samples.size());
  const SimulationResult r = simulate(long_run);
  Stats s;
  std::size_t count = 0;
  for (const auto& x : r.trajectory.samples) {
    if (x.t_orbits < 59.0 - 1e-9 || x.t_orbits > 60.0 - 1e-9) continue;
    const double e = angle(x.snapshot.n_L, spec.metrics.reference_L);
    s.mean += e;
    s.max = std::max(s.max, e);
    s.min = std::min(s.min, e);
    ++count;
  }
  s.mean /= static_cast<double>(count);
  EXPECT_EQ(count, samples.size());
  EXPECT_NEAR(p.mean * constants::deg_per_rad, s.mean * constants::deg_per_rad, 0.01);  // [deg] issue 12: to 0.01 deg
  EXPECT_NEAR((p.max - p.min) * constants::deg_per_rad, (s.max - s.min) * constants::deg_per_rad,
              0.01);                                         // [deg] the ripple
  EXPECT_NEAR(p.mean * constants::deg_per_rad, 4.17, 0.3);   // Fig. 8: "about 4 deg"
  EXPECT_LT((p.max - p.min) * constants::deg_per_rad, 2.0);  // Fig. 8: ripple below 2 deg
  // A simulation started on the response stays on it (to integration accuracy).
  sim::IntegrationOptions io = spec.integration;
  io.duration_orbits = 3.0;
  io.samples_per_orbit = static_cast<double>(samples.size());
  const sim::Trajectory on = sim::simulate(spec.plant, full_state(spec.plant, o.nodes.front()), io);
  double worst = 0.0;
  for (std::size_t i = 0; i < on.samples.size(); ++i) {
    worst = std::max(worst, angle(on.samples[i].snapshot.n_L, samples[i % samples.size()].n_L));
  }
  EXPECT_LT(worst, 1e-6);  // [rad]
}

struct Linearized {
  sim::Plant plant;
  numeric::NumericalEquilibrium eq;
};

/// The paper's case at omega_no/omega_o = -1.036 with damping and the control potential
/// toward III.A.2 at beta = 0.524 (Fig. 7), unperturbed.
Linearized fig7_unperturbed(double spin_gain) {
  const auto k = config::default_case().coefficients;
  sim::Plant p{k, sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse), {}, {}, {}};
  p.controls.damping_gain = 3e-3;
  p.controls.potential_gain = 1e-4;
  p.controls.target_L = model::normal_from_angles(0.524, constants::pi);
  p.controls.spin_gain = spin_gain;
  p.controls.spin_setpoint = -1.036 * k.orbit_rate;
  const auto eqs =
      numeric::numerical_equilibria(k, model::SunDirection::orbit_normal, p.controls.spin_setpoint, 3e-3, {},
                                    {control::control_term(p.controls.target_L, p.controls.potential_gain)});
  const auto best = std::min_element(eqs.begin(), eqs.end(), [&](const auto& a, const auto& b) {
    return angle(a.n_L, p.controls.target_L) < angle(b.n_L, p.controls.target_L);
  });
  return {p, *best};
}

TEST(PeriodicOrbit, TheSegmentsSideBySideGiveTheSameBitsAndCountEveryRightHandSide) {
  // The shooting integrates its segments on the job's threads: on one thread (an arena of one
  // slot, as `--threads 1`) and on every core the response, its samples and the number of
  // right-hand sides counted on the calling thread are the same.
  const auto spec = config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) +
                                                 "/analysis/fig8-robust-sun-offset-spin-error.json");
  const ForcedSystem sys(spec.plant);
  const std::vector<ReducedState> start{
      {spec.plant.controls.target_L, Eigen::Vector3d::Zero(), spec.plant.controls.spin_setpoint}};
  auto run = [&](unsigned threads, std::uint64_t& rhs) {
    PeriodicOrbit o;
    std::vector<ResponseSample> samples;
    internal::parallel_for(1, threads, [&](std::size_t) {
      const std::uint64_t before = rhs_evaluations();
      o = refine_periodic_orbit(sys, start);
      samples = sample_response(sys, o, spec.metrics.reference_L);
      rhs = rhs_evaluations() - before;
    });
    return std::pair{o, samples};
  };
  std::uint64_t rhs1 = 0, rhs_all = 0;
  const auto [a, sa] = run(1, rhs1);
  const auto [b, sb] = run(0, rhs_all);
  ASSERT_TRUE(a.converged());
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.multipliers, b.multipliers);
  EXPECT_EQ(a.monodromy, b.monodromy);
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t i = 0; i < sa.size(); ++i) EXPECT_EQ(sa[i].n_L, sb[i].n_L) << i;
  // The response keeps the samples it was solved with: measured from another reference they
  // are sample_response's, to the bit, without a second integration.
  const std::vector<ResponseSample> kept = referenced_samples(a, spec.metrics.reference_L);
  ASSERT_EQ(kept.size(), sa.size());
  for (std::size_t i = 0; i < sa.size(); ++i) {
    EXPECT_EQ(kept[i].t, sa[i].t) << i;
    EXPECT_EQ(kept[i].n_L, sa[i].n_L) << i;
    EXPECT_EQ(kept[i].pointing_error, sa[i].pointing_error) << i;
    EXPECT_EQ(kept[i].beta, sa[i].beta) << i;
  }
  EXPECT_GT(rhs1, 1000u);
  EXPECT_EQ(rhs1, rhs_all);
  // And the bound holds across the threads: a budget of a tenth of that stops the work.
  const RhsBudget tight(static_cast<double>(rhs1) / 10.0, "simulation.max_rhs_evaluations", "the test");
  EXPECT_THROW((void)refine_periodic_orbit(sys, start), budget_exceeded);
}

TEST(PeriodicOrbit, AtZeroPerturbationTheMultipliersAreExpLambdaT) {
  // Issue 12: the response is the equilibrium and mu = exp(lambda T), lambda the eigenvalues
  // of the damped linearization (numeric/stability, an independent derivation), to 1e-8.
  for (const double k_s : {0.0, 0.01}) {
    const Linearized c = fig7_unperturbed(k_s);
    const ForcedSystem sys(c.plant);
    const double w_n = c.plant.controls.spin_setpoint;
    const PeriodicOrbit o = refine_periodic_orbit(sys, {{c.eq.n_L, Eigen::Vector3d::Zero(), w_n}});
    ASSERT_TRUE(o.converged());
    for (const ReducedState& z : o.nodes) {
      EXPECT_LT(angle(z.n_L, c.eq.n_L), 1e-10);
      EXPECT_LT(z.omega_BL_L.norm(), 1e-12);
    }
    const auto& k = sys.coefficients();
    model::Potential source = model::environment_potential(k, model::sun_vector_L(model::SunDirection::orbit_normal));
    const auto term = control::control_term(c.plant.controls.target_L, c.plant.controls.potential_gain);
    source.add(term.kind, term.axis_L, term.gain);
    const auto branches = numeric::kink_branches(source, c.eq.n_L);
    ASSERT_EQ(branches.size(), 1u);  // III.A.2 at beta = 0.524 is off every kink
    const Eigen::Matrix4d a = numeric::damped_linearization(k, w_n, source, branches.front(), c.eq.n_L, 3e-3);
    std::vector<std::complex<double>> expected;
    const Eigen::EigenSolver<Eigen::Matrix4d> solver(a);  // named: eigenvalues() refers into it
    for (const auto& l : solver.eigenvalues()) expected.push_back(std::exp(l * sys.period()));
    if (k_s > 0.0) expected.emplace_back(std::exp(-k_s / k.inertia_normal * sys.period()), 0.0);  // the spin mode
    ASSERT_EQ(o.multipliers.size(), expected.size());
    EXPECT_EQ(o.trivial.size(), k_s > 0.0 ? 0u : 1u);  // omega_n conserved: the multiplier 1
    for (const auto& mu : o.multipliers) {
      double best = 1e9;
      for (const auto& e : expected) best = std::min(best, std::abs(mu - e));
      EXPECT_LT(best, 1e-8 * std::max(1.0, std::abs(mu))) << mu << " k_s " << k_s;
    }
  }
}

TEST(PeriodicOrbit, FloquetVerdictsAgreeWithSimulatedKicksOn200RandomCases) {
  // Issue 12: a 0.1 deg kick off a stable response decays, off an unstable one it grows;
  // checked with the full rigid-body simulator over N periods, N chosen so that the slowest
  // mode has changed by at least 10x (|mu_max|^N <= 0.1 or >= 10).
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // 200 in Release; 25 under the sanitizers, where each case costs ~3 s (the CI time limit).
  const int wanted = test::statistical_scale == 1 ? 200 : 25;
  int checked = 0, stable = 0, unstable = 0, tries = 0;
  while (checked < wanted && tries < 4 * wanted) {
    ++tries;
    Linearized c = fig7_unperturbed(u(rng) < 0.5 ? 0.0 : 0.01);
    sim::Plant& p = c.plant;
    p.controls.damping_gain = 1e-3 + 9e-3 * u(rng);
    // Three potential gains, so the unperturbed equilibria are found once per gain and spin mode.
    static constexpr double gains[] = {3e-5, 1e-4, 3e-4};
    p.controls.potential_gain = gains[static_cast<int>(3.0 * u(rng)) % 3];
    p.imperfections.sun_offset = 20.0 / constants::deg_per_rad * u(rng);
    p.imperfections.misalign_rotation = (16.0 * u(rng) - 8.0) / constants::deg_per_rad;
    if (p.controls.spin_gain > 0.0) p.imperfections.spin_setpoint_error = 0.3 * u(rng);
    // Start from a random equilibrium of the unperturbed, controlled case: most are unstable.
    static std::map<double, std::vector<numeric::NumericalEquilibrium>> cache;
    auto& eqs = cache[p.controls.potential_gain];
    if (eqs.empty()) {
      eqs = numeric::numerical_equilibria(p.coefficients, model::SunDirection::orbit_normal, p.controls.spin_setpoint,
                                          3e-3, {},
                                          {control::control_term(p.controls.target_L, p.controls.potential_gain)});
    }
    const auto& e = eqs[static_cast<std::size_t>(u(rng) * static_cast<double>(eqs.size())) % eqs.size()];
    const ForcedSystem sys(p);
    const double w_n = p.controls.spin_setpoint * (1.0 + p.imperfections.spin_setpoint_error);
    PeriodicOptions fast;
    fast.max_iterations = 10;  // a start that needs more is skipped, not a failure
    fast.tolerance = 1e-9;     // enough for a verdict
    const PeriodicOrbit o = refine_periodic_orbit(sys, {{e.n_L, Eigen::Vector3d::Zero(), w_n}}, fast);
    if (!o.converged() || o.verdict == equilibria::Verdict::marginal) continue;
    const double m = o.max_multiplier_modulus;
    if (std::abs(std::log(m)) < 0.05) continue;  // too close to 1 to tell in a few periods
    const int periods = std::clamp(static_cast<int>(std::ceil(std::log(10.0) / std::abs(std::log(m)))), 1, 30);
    // The kick: n turned by 0.1 deg about a random tangent axis.
    const ReducedState& z0 = o.nodes.front();
    const Eigen::Vector3d axis = z0.n_L.cross(Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5)).normalized();
    const double kick = 0.1 / constants::deg_per_rad;
    ReducedState z = z0;
    z.n_L = Eigen::AngleAxisd(kick, axis) * z0.n_L;
    z.omega_BL_L = z0.omega_BL_L - z.n_L.dot(z0.omega_BL_L) * z.n_L;
    sim::IntegrationOptions io;
    io.duration_orbits = periods;
    io.samples_per_orbit = 1.0;
    const sim::Trajectory tr = sim::simulate(p, full_state(p, z), io);
    const double after = angle(tr.samples.back().snapshot.n_L, z0.n_L);
    ++checked;
    if (o.verdict == equilibria::Verdict::stable) {
      ++stable;
      EXPECT_LT(after, kick) << "case " << tries << " |mu| " << m << " periods " << periods;
    } else {
      ++unstable;
      EXPECT_GT(after, kick) << "case " << tries << " |mu| " << m << " periods " << periods;
    }
  }
  EXPECT_EQ(checked, wanted) << tries << " tries";
  RecordProperty("tries", tries);
  EXPECT_GE(stable, wanted / 10);
  EXPECT_GE(unstable, wanted / 10);
}

TEST(PeriodicOrbit, NoSingularityAtThePoles) {
  // Fig. 5's case (I.A stable at omega_no/omega_o = 1.5, k_d = 3e-3), the sun 20 deg off the
  // normal: a response around beta = 0, and the unstable one around beta = pi (I.B).
  const auto k = config::default_case().coefficients;
  sim::Plant p{k, sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse), {}, {}, {}};
  p.controls.damping_gain = 3e-3;
  p.imperfections.sun_offset = 20.0 / constants::deg_per_rad;
  const ForcedSystem sys(p);
  for (const double z : {1.0, -1.0}) {
    const PeriodicOrbit o =
        refine_periodic_orbit(sys, {{Eigen::Vector3d(0.0, 0.0, z), Eigen::Vector3d::Zero(), 1.5 * k.orbit_rate}});
    ASSERT_TRUE(o.converged()) << z;
    EXPECT_EQ(o.trivial.size(), 1u);
    EXPECT_EQ(o.multipliers.size(), 4u);
    const auto s = sample_response(sys, o, Eigen::Vector3d(0.0, 0.0, z));
    double worst = 0.0;
    for (const auto& x : s) worst = std::max(worst, x.pointing_error);
    EXPECT_LT(worst, 0.6) << z;  // [rad] stays near its pole (I.B swings ~29 deg with the sun 20 deg off)
    EXPECT_EQ(o.verdict, z > 0 ? equilibria::Verdict::stable : equilibria::Verdict::unstable) << z;
  }
}

TEST(PeriodicOrbit, TheSecondSubharmonicOfAResponseIsItselfWithSquaredMultipliers) {
  const auto spec = config::load_simulation_file(std::string(SAILCONE_SOURCE_DIR) +
                                                 "/analysis/fig8-robust-sun-offset-spin-error.json");
  const ForcedSystem sys(spec.plant);
  const ReducedState start{spec.plant.controls.target_L, Eigen::Vector3d::Zero(), spec.plant.controls.spin_setpoint};
  const PeriodicOrbit one = refine_periodic_orbit(sys, {start});
  PeriodicOptions o2;
  o2.subharmonic = 2;
  const PeriodicOrbit two = find_periodic_orbit(sys, one.nodes.front(), o2);
  ASSERT_TRUE(one.converged());
  ASSERT_TRUE(two.converged());
  EXPECT_NEAR(two.period, 2.0 * one.period, 1e-9);
  EXPECT_LT(angle(two.nodes.front().n_L, one.nodes.front().n_L), 1e-9);
  ASSERT_EQ(two.multipliers.size(), one.multipliers.size());
  for (std::size_t i = 0; i < one.multipliers.size(); ++i) {
    EXPECT_NEAR(std::abs(two.multipliers[i]), std::norm(one.multipliers[i]), 1e-8);
  }
}

TEST(PeriodicOrbit, ChartCoordinatesInvertDisplacementsAndAreCarriedAcrossABasisJump) {
  const auto k = config::default_case().coefficients;
  sim::Plant p{k, sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse), {}, {}, {}};
  p.controls.spin_gain = 1e-3;  // omega_n a state: five coordinates a node
  p.controls.spin_setpoint = -1.036 * k.orbit_rate;
  p.imperfections.sun_offset = 0.5;
  const ForcedSystem sys(p);
  ASSERT_EQ(shooting_dimension(sys), 5);
  const double w_o = k.orbit_rate;
  // Two nodes whose n lie on either side of |n_y| = |n_z|, where the chart's basis is built on
  // another axis of L (z on one side, y on the other): 1e-6 rad apart.
  const Eigen::Vector3d n_a = Eigen::Vector3d(0.98, -0.1400005, -0.14).normalized();
  const Eigen::Vector3d n_b = Eigen::Vector3d(0.98, -0.1399995, -0.14).normalized();
  const Eigen::Vector3d w = Eigen::Vector3d(0.1, 0.3, 0.2) * w_o;
  const std::vector<ReducedState> a{{n_a, w - n_a.dot(w) * n_a, -1.0 * w_o}};
  const std::vector<ReducedState> b{{n_b, w - n_b.dot(w) * n_b, -1.0 * w_o}};
  EXPECT_TRUE(same_chart_axes(a, a));
  EXPECT_FALSE(same_chart_axes(a, b));
  // displace_nodes and chart_coordinates are each other's inverse (gnomonic in n, linear in
  // omega), in any chart.
  Eigen::VectorXd delta(5);
  delta << 2e-3, -1e-3, 0.05, -0.02, 0.01;
  const auto moved = displace_nodes(sys, a, delta);
  EXPECT_LT((chart_coordinates(sys, a, moved) - delta).lpNorm<Eigen::Infinity>(), 1e-13);
  EXPECT_LT((moved.front().n_L - displace_nodes(sys, a, chart_coordinates(sys, a, moved)).front().n_L).norm(), 1e-15);
  // In b's chart the same displacement has other coordinates (the basis jumped: not a small
  // change), and transport_displacement gives them: displacing b by the carried coordinates
  // moves it as displacing a by delta does, to the 1e-6 rad between a and b.
  const Eigen::VectorXd carried = transport_displacement(sys, a, b, delta);
  EXPECT_GT((carried - delta).norm(), 1e-3);
  const auto moved_b = displace_nodes(sys, b, carried);
  EXPECT_LT((moved_b.front().n_L - moved.front().n_L).norm(), 3e-6);
  EXPECT_LT((moved_b.front().omega_BL_L - moved.front().omega_BL_L).norm(), 3e-6 * w_o);
  EXPECT_DOUBLE_EQ(moved_b.front().omega_n, moved.front().omega_n);
  // Read in b's chart as they are, a's coordinates move n elsewhere: by about |delta|.
  EXPECT_GT((displace_nodes(sys, b, delta).front().n_L - moved.front().n_L).norm(), 1e-3);
  EXPECT_THROW((void)transport_displacement(sys, a, b, Eigen::VectorXd::Zero(4)), std::invalid_argument);
  // What a continuation carries: unchanged within one chart axis, transported across a jump.
  EXPECT_EQ(carry_displacement(sys, a, a, delta), delta);
  EXPECT_EQ(carry_displacement(sys, a, b, delta), carried);
}

TEST(PeriodicOrbit, OptionsOutsideTheirRangesAreRefusedNamingThem) {
  PeriodicOptions o;
  o.segments = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.subharmonic = 9;
  try {
    o.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "subharmonic: must be in [1, 8], got 9");
  }
}

}  // namespace
}  // namespace sailcone::periodic
