// sailcone — a curve of Hopf points of the autonomous reduced attitude dynamics in two
// parameters (the sun on the normal, the control torque misaligned about n: equilibria that
// lose stability through a complex pair), traced by pseudo-arclength continuation of the
// augmented system (as MatCont's and AUTO-07p's Hopf continuation; here the augmenting function
// is the real part of the critical pair, smooth where the pair is simple):
//   f(y; p1, p2) = 0   the equilibrium, y the chart coordinates of periodic/equilibrium_chart
//   Re lambda_c(Df(y); p1, p2) = 0
// five equations in (y, p1, p2), Jacobian by central differences, the chart re-centred on every
// point. Along the curve it monitors, and reports as codimension-two points:
//  * generalized_hopf (Bautin): the first Lyapunov coefficient changes sign;
//  * bogdanov_takens: the pair's frequency goes to zero (the curve stops where the pair is real);
//  * zero_hopf (fold-Hopf): the product of the other two eigenvalues changes sign (a real one
//    through zero);
//  * double_hopf: the other pair's real part changes sign.
// Each is located on the curve, as MatCont locates its test functions' zeros: the curve is
// followed again from the point before the sign change by the same corrector, at arclengths
// chosen by the Illinois variant of regula falsi (linear interpolation between the two points
// only where that fails).
//
// The same tracer follows a fold curve (`CurveType::fold`, a limit point of equilibria, MatCont's
// LP curve, Kuznetsov Sec. 8.2): the augmenting function is then the minimally augmented fold
// function g of [A b; c^T 0] [v; g] = [0; 1] (Govaerts 2000), A the chart Jacobian, b and c its
// left and right null vectors at the step's start. g is zero exactly where A is singular and stays
// smooth through a Bogdanov-Takens point (where the real eigenvalue nearest zero does not, two
// real eigenvalues meeting there), so the curve goes on through it. It monitors
//  * cusp: the fold's quadratic coefficient a = 1/2 w^T D^2 f(v, v) changes sign (v, w the right
//    and left null vectors, w^T v = 1; Kuznetsov Sec. 8.2.1), except where it does so through the
//    pole of a Bogdanov-Takens point;
//  * bogdanov_takens: the product of the other eigenvalues changes sign (a second one through
//    zero), or, where the curve ends short of it, the second real eigenvalue shrinking to zero;
//  * zero_hopf: the other complex pair's real part changes sign.
//
// And a nonsmooth-fold curve (`CurveType::nonsmooth_fold`), the piecewise-smooth counterpart of a
// fold curve: the equilibria that lie on a kink of the torques (n.v = 0, n.s = 0 or n.n_o = 0,
// docs/corrections.md §11), boundary equilibria, the augmenting function being the kink function
// itself. The field is continuous but not smooth there, so each point carries the two one-sided
// Jacobians J+ and J- (differences taken 1e-5 into each side). By Feigin's condition for
// continuous piecewise-smooth systems (di Bernardo et al., Piecewise-smooth Dynamical Systems,
// 2008, Sec. 5.2), a boundary equilibrium is a nonsmooth fold where det J+ det J- < 0 (the
// equilibria of the two sides meet and vanish) and a border crossing where it is > 0. It
// monitors
//  * boundary_fold: det J+ or det J- changes sign (a smooth fold curve of that side ends on the
//    kink, and the point's kind changes);
//  * boundary_hopf: a complex pair of J+ or J- crosses the imaginary axis (a Hopf curve of that
//    side ends on the kink).
//
// And a branch-point curve (`CurveType::branch_point`): where a symmetry holds (the reflection
// r -> -r of Fig. 7's case while the target lies in the plane n.r = 0), the branch points of the
// symmetric branch (pitchforks) are where its eigenvalue of the antisymmetric direction is zero:
// the same augmenting function as a fold, codimension one because of the symmetry. The points
// stay on the symmetric branch; a = 1/2 w^T D^2 f(v, v) is zero there by the symmetry (v and w
// antisymmetric, D^2 f(v, v) symmetric), so it is reported as the check of the symmetry and no
// cusp is sought; the same fold function, bogdanov_takens and zero_hopf as on a fold curve.
#pragma once

#include <complex>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sailcone/periodic/forced_system.hpp"

namespace sailcone::periodic {

/// The plant and its inertial spin [rad/s] at (p1, p2), each in its own unit. Throws
/// std::invalid_argument for a value outside a parameter's range (a failed step).
struct PlantWithSpin {
  sim::Plant plant;
  double omega_n;
};
using PlantAt2 = std::function<PlantWithSpin(double, double)>;

enum class CurveType { hopf, fold, branch_point, nonsmooth_fold };

/// The checks every two-parameter curve's options share (Hopf, fold, Neimark-Sacker, folds of
/// responses): a finite box with p1_min < p1_max and p2_min < p2_max, max_points in [2, 10000],
/// max_step in [1e-4, 1]. Throws std::invalid_argument naming the field.
void validate_curve_box(double p1_min, double p1_max, double p2_min, double p2_max, std::size_t max_points,
                        double max_step);

struct HopfCurveOptions {
  CurveType type = CurveType::hopf;   ///< which bifurcation point the curve is made of
  double p1_min = 0.0, p1_max = 1.0;  ///< the box the curve stays in (each in its unit)
  double p2_min = 0.0, p2_max = 1.0;
  std::size_t max_points = 100;  ///< [-] in each direction from the start
  /// [-] the longest step in arclength: chart coordinates (rad, omega/omega_o) and each parameter
  /// as a fraction of its side of the box.
  double max_step = 0.05;
  bool lyapunov = true;  ///< the first Lyapunov coefficient at every point
  /// [-] nonsmooth-fold curves: the kink the equilibria lie on, an index of
  /// ForcedSystem::kink_functions (0: n.v, 1: n.s, 2: n.n_o).
  int kink = 0;
  void validate() const;
};

struct HopfCurvePoint {
  double p1, p2;
  Eigen::Vector3d n_L;                            ///< [-] the equilibrium
  double frequency;                               ///< [rad/s] of the critical pair (0 on a fold curve)
  std::vector<std::complex<double>> eigenvalues;  ///< [-] / omega_o
  std::optional<double> lyapunov_coefficient;     ///< [-] (periodic/hopf_criticality), Hopf curves
  std::optional<double> fold_coefficient;  ///< [-] a = 1/2 w^T D^2 f(v, v) in the chart, fold and branch-point curves
  /// [-] fold curves: v in L components (dn_L, d omega_L / omega_o), oriented continuously along
  /// the curve: a's sign depends on v's, so only an oriented v makes a sign change a cusp.
  Eigen::Matrix<double, 6, 1> fold_null_vector_L = Eigen::Matrix<double, 6, 1>::Zero();
  /// [-] / omega_o nonsmooth-fold curves: `eigenvalues` are the one-sided Jacobian's on the side
  /// where the kink function is positive, these on the side where it is negative.
  std::vector<std::complex<double>> eigenvalues_negative_side;
  /// Nonsmooth-fold curves: "nonsmooth_fold" where the one-sided Jacobians' determinants have
  /// opposite signs (the equilibria of the two sides meet on the kink and vanish), else
  /// "border_crossing" (one equilibrium crosses the kink).
  std::string border;
};

struct Codim2Point {
  std::string type;  ///< generalized_hopf, bogdanov_takens, zero_hopf, double_hopf, cusp
  double p1, p2;
  std::size_t point;  ///< between curve points point - 1 and point
};

/// A two-parameter curve's box in its scaled coordinates, [0, 1]^2 (to 1e-12).
[[nodiscard]] bool inside_box(const Eigen::Vector2d& s);
/// Where a step from `from` (inside) to `to` (outside) first leaves the box: the side (0 for
/// p1, 1 for p2), its bound (0 or 1) and the fraction of the step there.
struct BoxExit {
  int side = 0;
  double bound = 0.0;
  double fraction = 1.0;
};
[[nodiscard]] BoxExit box_exit(const Eigen::Vector2d& from, const Eigen::Vector2d& to);
/// The point between curve points (a1, a2) and (b1, b2), before point `i`, where a test function
/// going from f0 to f1 changes sign, by linear interpolation; nullopt when it does not (or is
/// not finite).
[[nodiscard]] std::optional<Codim2Point> sign_change(const char* type, std::size_t i, double f0, double f1, double a1,
                                                     double a2, double b1, double b2);

struct HopfCurve {
  std::vector<HopfCurvePoint> points;  ///< in order along the curve
  std::vector<Codim2Point> codim2;
  std::string stop_reason;  ///< how each end stopped
};

/// The Hopf (or fold, options.type) curve through the point of that type at (p1, p2) near the
/// equilibrium `near`, in both directions. Throws std::invalid_argument when the start is not
/// such a point (no complex pair, or no real eigenvalue, on the axis after Newton).
[[nodiscard]] HopfCurve continue_hopf_curve(const PlantAt2& plant_at, const Eigen::Vector3d& near_L, double p1,
                                            double p2, const HopfCurveOptions& options);

}  // namespace sailcone::periodic
