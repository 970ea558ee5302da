// The one compiled copy of Eigen's eigenvalue solver (internal/eigen_solvers) still finds
// eigenvalues fixed by construction: a similarity transform of a block-diagonal matrix whose
// blocks' eigenvalues are known in closed form.
#include "sailcone/internal/eigen_solvers.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <gtest/gtest.h>

namespace sailcone {
namespace {

using cd_es = std::complex<double>;

std::vector<cd_es> sorted_es(const Eigen::VectorXcd& v) {
  std::vector<cd_es> s(v.data(), v.data() + v.size());
  std::sort(s.begin(), s.end(),
            [](cd_es a, cd_es b) { return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag(); });
  return s;
}

// Block diagonal: [[a, -b], [b, a]] has a ± ib; an upper triangular block has its diagonal.
Eigen::MatrixXd known_spectrum(Eigen::Index n) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
  d.block<2, 2>(0, 0) << -0.3, -1.7, 1.7, -0.3;
  for (Eigen::Index i = 2; i < n; ++i) {
    d(i, i) = 0.5 * static_cast<double>(i);
    if (i + 1 < n) d(i, i + 1) = 1.0;
  }
  Eigen::MatrixXd s(n, n);  // well conditioned: identity plus a small fixed perturbation
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) s(i, j) = (i == j ? 1.0 : 0.0) + 0.1 * std::sin(1.0 + 3.0 * i + 7.0 * j);
  return s * d * s.inverse();
}

std::vector<cd_es> expected_es(Eigen::Index n) {
  std::vector<cd_es> e{{-0.3, -1.7}, {-0.3, 1.7}};
  for (Eigen::Index i = 2; i < n; ++i) e.emplace_back(0.5 * static_cast<double>(i), 0.0);
  std::sort(e.begin(), e.end(),
            [](cd_es a, cd_es b) { return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag(); });
  return e;
}

TEST(EigenSolvers, TheDynamicSizeSolverFindsAKnownSpectrumAndItsEigenvectors) {
  const Eigen::MatrixXd a = known_spectrum(5);
  const Eigen::EigenSolver<Eigen::MatrixXd> es(a);
  ASSERT_EQ(es.info(), Eigen::Success);
  const auto got = sorted_es(es.eigenvalues());
  const auto want = expected_es(5);
  // The triangular block's defect-free distinct eigenvalues are well conditioned: 1e-12.
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_LT(std::abs(got[i] - want[i]), 1e-12) << i;
  for (Eigen::Index k = 0; k < 5; ++k) {
    const Eigen::VectorXcd v = es.eigenvectors().col(k);
    EXPECT_LT((a.cast<cd_es>() * v - es.eigenvalues()(k) * v).norm(), 1e-12 * v.norm()) << k;
  }
}

TEST(EigenSolvers, TheFourByFourSolverFindsAKnownSpectrumWithoutEigenvectors) {
  const Eigen::Matrix4d a = known_spectrum(4);
  const Eigen::EigenSolver<Eigen::Matrix4d> es(a, false);
  ASSERT_EQ(es.info(), Eigen::Success);
  const auto got = sorted_es(es.eigenvalues());
  const auto want = expected_es(4);
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_LT(std::abs(got[i] - want[i]), 1e-12) << i;
}

}  // namespace
}  // namespace sailcone
