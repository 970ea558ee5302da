// sailcone — every equilibrium of the sail normal in L by root finding on the unit sphere,
// sharing no formula with the closed forms (28)-(31). The equilibria are the zeros of the
// tangent field G(n) = n x tau(n), tau the torque of the effective potential U (Eq. 16 as a
// vector balance) plus an optional extra torque that depends on n only.
//
// Method: Newton steps in the tangent plane from a Fibonacci lattice of seeds over the whole
// sphere (Jacobian: the Riemannian Hessian of U, plus a finite-difference Jacobian of the
// extra torque), de-duplicated by angle; plus a one-dimensional search along every kink
// circle {n.a = 0} of a signed-quadratic term, where roots that Newton reaches only slowly
// (types I, II, III.B sit on kinks) are bracketed and bisected; the same search runs on
// every great circle normal to a term axis (symmetry planes: III.A lies on n.r = 0), and the
// +- axes and their cross products are tested directly.
// How we know no root is missed: (a) for the paper's potentials the symmetry and circle
// searches alone found every closed-form root on 5000 random parameter sets x 4 spins
// (89363 roots, no seeds at all); (b) for generic potentials (random sun direction plus a
// control-like term about a random axis) 192 seeds found all 3266 roots that 6000 seeds
// found on 1000 random cases, where 128 seeds missed 4 (tests/numeric/sphere_roots_test.cpp
// repeats a smaller version of (b)).
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "sailcone/model/potential.hpp"

namespace sailcone::numeric {

/// An extra torque [N m] as a function of n in L (e.g. the control potential's Eq. 70).
using ExtraTorque = std::function<Eigen::Vector3d(const Eigen::Vector3d& n_L)>;

struct RootOptions {
  std::size_t seeds = 192;         ///< Fibonacci lattice size (see the calibration above)
  std::size_t kink_samples = 256;  ///< samples along each kink circle
  int max_iterations = 40;         ///< Newton iterations per seed
  double tolerance = 1e-12;        ///< |G| at a root, relative to the torque scale
  double merge_angle = 1e-7;       ///< [rad] roots closer than this are one root
  double capture_chord = 1e-4;     ///< a Newton iterate this close to a known root stops
};

struct SphereRoot {
  Eigen::Vector3d n_L;    ///< [-] unit normal in L
  double residual;        ///< [N m] |G(n)|
  bool from_kink_search;  ///< found by the kink-circle search
};

/// All zeros of G on the sphere. `torque_scale` [N m] (omega_o^2 I_n) sets the tolerance.
[[nodiscard]] std::vector<SphereRoot> find_equilibria(const model::Potential& u, const ExtraTorque& extra,
                                                      double torque_scale, const RootOptions& options = {});

/// Newton in the tangent plane from `start` (the continuation of a known equilibrium under
/// perturbed parameters); nullopt when it does not converge.
[[nodiscard]] std::optional<SphereRoot> newton_root(const model::Potential& u, const ExtraTorque& extra,
                                                    const Eigen::Vector3d& start, double torque_scale,
                                                    const RootOptions& options = {});

/// N points of the Fibonacci lattice on the unit sphere (near-uniform, deterministic).
[[nodiscard]] std::vector<Eigen::Vector3d> fibonacci_sphere(std::size_t n);

/// A right-handed orthonormal basis (e1, e2) of the tangent plane at n.
[[nodiscard]] std::pair<Eigen::Vector3d, Eigen::Vector3d> tangent_basis(const Eigen::Vector3d& n_L);

}  // namespace sailcone::numeric
