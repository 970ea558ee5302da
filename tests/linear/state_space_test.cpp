// The linear model (linear/state_space) against truths that share no code with it:
//  * the loop algebra A = A_open - B K (three separate differentiations);
//  * det(A) = det(H) / I_T^2, H the tangent Hessian of the effective potential V_2 (Eq. 34,
//    docs/corrections.md §7-8) plus the control potential (68) in the same chart: for
//    theta' = J w and I_T w' = J H theta + (damping, gyroscopic) w, det A = det(H) / I_T^2;
//  * at 300 random cases, the eigenvalues of A equal those of numeric::damped_linearization
//    (another basis, another code path) to 1e-7 of omega_o, and A's verdict equals the
//    Hessian's wherever neither is marginal (full damping: stable iff a minimum of V_2);
//  * with the spin control, the spin mode's eigenvalue is -k_s / I_n (Eq. 65 alone moves
//    omega_n, as the torque about n enters nothing else at an equilibrium).
#include "sailcone/linear/state_space.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/internal/eigen_solvers.hpp"
#include "sailcone/numeric/sphere_roots.hpp"
#include "sailcone/numeric/stability.hpp"
#include "sailcone/numeric/verification.hpp"
#include "support/paper_reference.hpp"

namespace sailcone::linear {
namespace {

sim::Plant plant_of(const model::Coefficients& k, double k_d, double k_n, const Eigen::Vector3d& target) {
  sim::Plant p;
  p.coefficients = k;
  p.inertia_C = sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse);
  p.controls.damping_gain = k_d;
  p.controls.potential_gain = k_n;
  p.controls.target_L = target;
  return p;
}

Eigen::Vector3d unit(double beta, double phi) {
  return {-std::sin(beta) * std::sin(phi), std::sin(beta) * std::cos(phi), std::cos(beta)};
}

Eigen::VectorXcd sorted(Eigen::VectorXcd v) {
  std::sort(v.data(), v.data() + v.size(),
            [](auto a, auto b) { return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag(); });
  return v;
}

TEST(StateSpace, TheClosedLoopIsTheOpenLoopMinusBK) {
  const model::Coefficients k = test::paper_coefficients();
  sim::Plant p = plant_of(k, 3e-3, 1e-4, unit(0.524, constants::pi));
  p.controls.spin_gain = 0.01;
  p.controls.spin_setpoint = -1.036 * k.orbit_rate;
  p.imperfections.misalign_rotation = -6.0 * constants::rad_per_deg;
  OperatingPoint op{unit(0.524, constants::pi), p.controls.spin_setpoint, {}};
  ASSERT_TRUE(refine_operating_point(p, op));
  const StateSpace s = linearize_plant(p, op);
  ASSERT_EQ(s.A.rows(), 5);
  ASSERT_EQ(s.B.cols(), 3);
  EXPECT_LT((s.A - (s.A_open - s.B * s.K)).norm(), 1e-8 * s.A.norm());
  EXPECT_TRUE(s.D.isZero());
  EXPECT_EQ(s.C.rows(), 3);
  EXPECT_LT(s.residual, 1e-12 * k.torque_scale());
}

TEST(StateSpace, DeterminantIsTheHessiansOverTheTransverseInertiaSquared) {
  const model::Coefficients k = test::paper_coefficients();
  const Eigen::Vector3d target = unit(0.524, constants::pi);
  const double omega_n = -1.036 * k.orbit_rate;
  for (double k_n : {0.0, 1e-5, 1e-4}) {
    const sim::Plant p = plant_of(k, 3e-3, k_n, target);
    std::vector<model::PotentialTerm> control;
    if (k_n > 0.0) control.push_back(control::control_term(target, k_n));
    for (const auto& e :
         numeric::numerical_equilibria(k, model::SunDirection::orbit_normal, omega_n, 3e-3, {}, control)) {
      model::Potential u = model::effective_potential_terms(k, Eigen::Vector3d::UnitZ(), omega_n);
      for (const auto& t : control) u.add(t.kind, t.axis_L, t.gain);
      if (numeric::kink_branches(u, e.n_L).size() > 1) continue;  // one-sided: checked elsewhere
      OperatingPoint op{e.n_L, omega_n, {}};
      const StateSpace s = linearize_plant(p, op);
      const Eigen::Matrix3d h = u.sphere_hessian(e.n_L);
      Eigen::Matrix2d t;
      t << s.e1_L.dot(h * s.e1_L), s.e1_L.dot(h * s.e2_L), s.e2_L.dot(h * s.e1_L), s.e2_L.dot(h * s.e2_L);
      const double expected = t.determinant() / (k.inertia_transverse * k.inertia_transverse);
      EXPECT_NEAR(s.A.determinant(), expected, 1e-6 * std::abs(expected) + 1e-12 * std::pow(k.orbit_rate, 4))
          << "k_n " << k_n << " at beta " << e.beta << ", phi " << e.phi;
    }
  }
}

TEST(StateSpace, EigenvaluesAgreeWithTheDampedLinearizationAndVerdictsWithTheHessianAt300RandomCases) {
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const model::Coefficients base = test::paper_coefficients();
  int compared = 0;
  int verdicts = 0;
  for (int c = 0; c < 300; ++c) {
    model::Coefficients k = base;
    k.tau_am *= 0.2 + 2.0 * u01(rng);
    k.tau_sm *= 0.2 + 2.0 * u01(rng);
    k.inertia_transverse = base.inertia_transverse * (0.6 + 0.8 * u01(rng));
    k.inertia_normal = std::min(1.9 * k.inertia_transverse, base.inertia_normal * (0.6 + 0.8 * u01(rng)));
    const double omega_n = (-3.0 + 4.0 * u01(rng)) * k.orbit_rate;
    const double k_d = std::pow(10.0, -4.0 + 2.5 * u01(rng));
    const double k_n = u01(rng) < 0.5 ? 0.0 : std::pow(10.0, -6.0 + 2.0 * u01(rng));
    const Eigen::Vector3d target = unit(constants::pi * u01(rng), 2.0 * constants::pi * u01(rng));
    const sim::Plant p = plant_of(k, k_d, k_n, target);
    std::vector<model::PotentialTerm> control;
    if (k_n > 0.0) control.push_back(control::control_term(target, k_n));
    model::Potential src = model::environment_potential(k, Eigen::Vector3d::UnitZ());
    for (const auto& t : control) src.add(t.kind, t.axis_L, t.gain);
    for (const auto& e :
         numeric::numerical_equilibria(k, model::SunDirection::orbit_normal, omega_n, k_d, {}, control)) {
      const auto branches = numeric::kink_branches(src, e.n_L);
      if (branches.size() > 1) continue;
      const StateSpace s = linearize_plant(p, OperatingPoint{e.n_L, omega_n, {}});
      const Eigen::Matrix4d ref = numeric::damped_linearization(k, omega_n, src, branches.front(), e.n_L, k_d);
      const Eigen::VectorXcd a = sorted(Eigen::EigenSolver<Eigen::MatrixXd>(s.A, false).eigenvalues());
      const Eigen::VectorXcd b = sorted(Eigen::EigenSolver<Eigen::MatrixXd>(ref, false).eigenvalues());
      EXPECT_LT((a - b).norm(), 1e-7 * k.orbit_rate) << "case " << c << " at beta " << e.beta;
      ++compared;
      double worst = -1e300;
      for (Eigen::Index i = 0; i < a.size(); ++i) worst = std::max(worst, a(i).real());
      const auto& hv = e.hessian.verdict;
      if (hv != equilibria::Verdict::marginal && std::abs(worst) > 1e-7 * k.orbit_rate) {
        EXPECT_EQ(worst < 0.0, hv == equilibria::Verdict::stable) << "case " << c;
        ++verdicts;
      }
    }
  }
  EXPECT_GT(compared, 600);
  EXPECT_GT(verdicts, 500);
}

TEST(StateSpace, TheSpinModeIsTheSpinGainOverTheAxialInertia) {
  const model::Coefficients k = test::paper_coefficients();
  sim::Plant p = plant_of(k, 5e-3, 1e-4, unit(0.524, constants::pi));
  p.controls.spin_gain = 0.01;
  p.controls.spin_setpoint = -1.036 * k.orbit_rate;
  OperatingPoint op{unit(0.524, constants::pi), p.controls.spin_setpoint, {}};
  ASSERT_TRUE(refine_operating_point(p, op));
  const StateSpace s = linearize_plant(p, op);
  // Eq. (65) acts on omega_n alone: A's last row is -k_s / I_n on dw_n and 0 elsewhere.
  EXPECT_NEAR(s.A(4, 4), -0.01 / k.inertia_normal, 1e-9 * 0.01 / k.inertia_normal);
  EXPECT_LT(s.A.row(4).head(4).norm(), 1e-9 * s.A.norm());
  EXPECT_EQ(s.states.back().name, "dw_n");
  EXPECT_TRUE(s.trivial.empty());
}

TEST(StateSpace, WithoutSpinControlTheSpinIsAParameterAndSaidSo) {
  const model::Coefficients k = test::paper_coefficients();
  const sim::Plant p = plant_of(k, 3e-3, 0.0, unit(0.524, constants::pi));
  const auto eqs = numeric::numerical_equilibria(k, model::SunDirection::orbit_normal, -1.036 * k.orbit_rate, 3e-3);
  ASSERT_FALSE(eqs.empty());
  const StateSpace s = linearize_plant(p, OperatingPoint{eqs.front().n_L, -1.036 * k.orbit_rate, {}});
  EXPECT_EQ(s.A.rows(), 4);
  EXPECT_EQ(s.B.cols(), 2);
  ASSERT_EQ(s.trivial.size(), 1u);
  EXPECT_NE(s.trivial.front().find("conserved"), std::string::npos);
}

TEST(StateSpace, TheChartIsConeAndClockAwayFromThePoles) {
  const Chart c = chart_at(unit(0.524, constants::pi));
  EXPECT_EQ(c.name, "cone_clock");
  // e1 = dn/dbeta by finite differences of Eq. (14).
  const Eigen::Vector3d d = (unit(0.524 + 1e-7, constants::pi) - unit(0.524 - 1e-7, constants::pi)) / 2e-7;
  EXPECT_LT((c.e1_L - d.normalized()).norm(), 1e-8);
  EXPECT_LT((c.e1_L.cross(c.e2_L) - unit(0.524, constants::pi)).norm(), 1e-12);
  EXPECT_EQ(chart_at(Eigen::Vector3d::UnitZ()).name, "radial_along_track");
}

TEST(StateSpace, TheForcedCaseIsRefusedNamingTheKey) {
  sim::Plant p = plant_of(test::paper_coefficients(), 3e-3, 0.0, Eigen::Vector3d::UnitZ());
  p.imperfections.sun_offset = 0.3;
  try {
    (void)linearize_plant(p, OperatingPoint{Eigen::Vector3d::UnitZ(), 0.0, {}});
    FAIL() << "not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sun_offset_deg"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sailcone::linear
