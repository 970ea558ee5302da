// sailcone internal — the symmetric second and third derivatives B(u, v) and C(u, v, w) of a
// function g: R^n -> R^n at 0, from its values along lines (central stencils, then
// polarization), for complex arguments by multilinearity: what the normal-form coefficients
// need (numeric/lyapunov_coefficient for a Hopf point of a field, numeric/
// neimark_sacker_coefficient for a Neimark-Sacker point of a map). Not installed.
#pragma once

#include <complex>
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace sailcone::internal {

/// The eigenvector q of A for its eigenvalue `lambda` (the solver's column k, <q, q> = 1) and
/// the adjoint p (A^T p = conj(lambda) p) with <p, q> = p^H q = 1: the pair both normal forms use.
struct CriticalPair {
  Eigen::VectorXcd q;
  Eigen::VectorXcd p;
};
[[nodiscard]] CriticalPair critical_pair(const Eigen::MatrixXd& a, const Eigen::VectorXcd& eigenvector,
                                         std::complex<double> lambda);

class MultilinearForms {
 public:
  using Function = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;
  /// `g` is kept by reference; `h` the step along each line (g's argument should be O(1)). One
  /// object is used on one thread: it keeps every value of g it took (see evaluations()).
  MultilinearForms(const Function& g, double h) : g_(g), h_(h) {}
  /// B(x, x) = d^2/ds^2 g(s x) at 0, by the 3-point stencil (g(0) = 0 need not hold).
  [[nodiscard]] Eigen::VectorXd b(const Eigen::VectorXd& x) const;
  /// C(x, x, x) = d^3/ds^3 g(s x) at 0, by the 5-point stencil.
  [[nodiscard]] Eigen::VectorXd c(const Eigen::VectorXd& x) const;
  /// B(u, v) by polarization.
  [[nodiscard]] Eigen::VectorXd b(const Eigen::VectorXd& u, const Eigen::VectorXd& v) const;
  /// B for complex arguments, bilinear (no conjugation).
  [[nodiscard]] Eigen::VectorXcd b(const Eigen::VectorXcd& u, const Eigen::VectorXcd& v) const;
  /// C(q, q, conj q) = C(a,a,a) + C(a,b,b) + i (C(a,a,b) + C(b,b,b)), q = a + i b, the mixed terms
  /// by polarization of the cubic form.
  [[nodiscard]] Eigen::VectorXcd c_qqqbar(const Eigen::VectorXcd& q) const;
  /// Values of g taken so far. The stencils of one normal form meet at the same points again
  /// (B(q, q) and B(q, conj q) polarize over the same lines, B(u, 0) takes g at u's stencil twice,
  /// C's stencil along 2 h x is B's along h (2 x), and every B needs g(0)): each distinct argument is
  /// evaluated once, so the forms are the same bits at about half the evaluations of g (for the
  /// Neimark-Sacker coefficient, 41 period maps where there were 81).
  [[nodiscard]] std::size_t evaluations() const { return memo_.size(); }

 private:
  /// g(x), from the values already taken when x equals one of their arguments element by element.
  [[nodiscard]] Eigen::VectorXd at(const Eigen::VectorXd& x) const;

  const Function& g_;
  double h_;
  mutable std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> memo_;  ///< (x, g(x))
};

}  // namespace sailcone::internal
