// sailcone — the first Lyapunov coefficient l1 of a Hopf point of a vector field, which says
// whether the loss of stability is soft or hard (Kuznetsov, Elements of Applied Bifurcation
// Theory, 3rd ed., Eq. 3.20 and §10.2; the formula MatCont's and BifurcationKit's Hopf normal
// forms evaluate):
//   l1 = 1/(2 w) Re[ <p, C(q,q,qb)> - 2 <p, B(q, A^-1 B(q,qb))> + <p, B(qb, (2iw - A)^-1 B(q,q))> ]
// with A q = i w q, A^T p = -i w p, <p, q> = 1, <q, q> = 1, and B, C the second and third
// derivatives of the field at the equilibrium. l1 < 0: supercritical (a small stable cycle
// grows like the square root of the distance to the point); l1 > 0: subcritical (the state
// jumps away). Here B and C come from central differences of the field (by polarization of
// its second and third directional derivatives), so the field need only be evaluated.
#pragma once

#include <functional>
#include <optional>

#include <Eigen/Core>

namespace sailcone::numeric {

/// A vector field y -> dy/dt on R^n, with an equilibrium at y = 0.
using VectorField = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

struct HopfCoefficient {
  double frequency;             ///< [1/time] w, the imaginary part of the crossing pair
  double real_part;             ///< [1/time] its real part (zero at the exact point)
  double lyapunov_coefficient;  ///< l1, in the field's own units (with <q, q> = 1)
};

/// l1 at the equilibrium y = 0 of g (dimension `dim` >= 2), for the complex pair of A = Dg(0)
/// nearest the imaginary axis; nullopt when A has no complex pair. `h` is the step of the
/// differences in y (the field's state should be O(1)).
[[nodiscard]] std::optional<HopfCoefficient> first_lyapunov_coefficient(const VectorField& g, int dim, double h = 1e-3);

}  // namespace sailcone::numeric
