// sailcone internal — the symmetric second and third derivatives B(u, v) and C(u, v, w) of a
// function g: R^n -> R^n at 0, from its values along lines (central stencils, then
// polarization), for complex arguments by multilinearity: what the normal-form coefficients
// need (numeric/lyapunov_coefficient for a Hopf point of a field, numeric/
// neimark_sacker_coefficient for a Neimark-Sacker point of a map). Not installed.
#pragma once

#include <complex>
#include <functional>
#include <optional>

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
  /// object is used on one thread: it keeps g(0), which every second-derivative stencil needs.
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

 private:
  const Function& g_;
  double h_;
  mutable std::optional<Eigen::VectorXd> g0_;  ///< g(0), evaluated once (each b(x) needs it)
};

}  // namespace sailcone::internal
