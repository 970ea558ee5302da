#include "sailcone/linear/modal_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "sailcone/internal/eigen_solvers.hpp"

namespace sailcone::linear {

namespace {

bool damp_order(const Mode& a, const Mode& b) {
  if (a.natural_frequency != b.natural_frequency) return a.natural_frequency < b.natural_frequency;
  return a.eigenvalue.imag() < b.eigenvalue.imag();
}

}  // namespace

Mode mode_of(std::complex<double> lambda, double orbit_rate) {
  Mode m;
  m.eigenvalue = lambda;
  m.natural_frequency = std::abs(lambda);
  m.natural_frequency_per_orbit = m.natural_frequency / orbit_rate;
  m.damping_ratio = -std::cos(std::arg(lambda));
  const double period = 2.0 * std::numbers::pi / orbit_rate;
  if (lambda.real() < 0.0) m.time_to_half_orbits = std::numbers::ln2 / -lambda.real() / period;
  if (lambda.real() > 0.0) m.time_to_double_orbits = std::numbers::ln2 / lambda.real() / period;
  return m;
}

std::vector<Mode> modal_table(const StateSpace& s) {
  const Eigen::Index n = s.A.rows();
  // Rates in omega_o so that an eigenvector's components compare across units.
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(n);
  for (Eigen::Index i = 2; i < n; ++i) scale(i) = 1.0 / s.orbit_rate;
  const Eigen::MatrixXd scaled = scale.asDiagonal() * s.A * scale.cwiseInverse().asDiagonal();
  const Eigen::EigenSolver<Eigen::MatrixXd> es(scaled, true);
  std::vector<Mode> modes;
  std::vector<double> spin_share;
  for (Eigen::Index i = 0; i < n; ++i) {
    modes.push_back(mode_of(es.eigenvalues()(i), s.orbit_rate));
    const Eigen::VectorXcd v = es.eigenvectors().col(i);
    spin_share.push_back(s.spin_state ? std::abs(v(4)) / v.norm() : 0.0);
  }
  // Name the spin mode first (it lives in dw_n), then the transverse pairs.
  std::vector<std::size_t> transverse;
  for (std::size_t i = 0; i < modes.size(); ++i) {
    if (spin_share[i] > 0.9)
      modes[i].name = "spin";
    else
      transverse.push_back(i);
  }
  std::vector<std::size_t> upper;  // one of each oscillatory pair
  for (std::size_t i : transverse) {
    if (modes[i].eigenvalue.imag() > 0.0) upper.push_back(i);
  }
  const bool two_pairs = upper.size() == 2 && transverse.size() == 4;
  double fast = 0.0;
  double slow = 0.0;
  if (two_pairs) {
    fast = std::max(modes[upper[0]].natural_frequency, modes[upper[1]].natural_frequency);
    slow = std::min(modes[upper[0]].natural_frequency, modes[upper[1]].natural_frequency);
  }
  for (std::size_t i : transverse) {
    if (two_pairs && fast > 2.0 * slow) {
      modes[i].name = modes[i].natural_frequency > std::sqrt(fast * slow) ? "nutation" : "coning (precession)";
    } else {
      modes[i].name = "transverse";
    }
  }
  std::stable_sort(modes.begin(), modes.end(), damp_order);
  return modes;
}

std::vector<Mode> floquet_table(const std::vector<std::complex<double>>& multipliers, double period,
                                double orbit_rate) {
  std::vector<Mode> modes;
  for (const std::complex<double>& mu : multipliers) {
    Mode m = mode_of(std::log(mu) / period, orbit_rate);
    m.multiplier = mu;
    m.name =
        std::abs(mu.imag()) <= 1e-12 * std::abs(mu) && mu.real() < 0.0 ? "period-doubling type (mu < 0)" : "Floquet";
    modes.push_back(m);
  }
  std::stable_sort(modes.begin(), modes.end(), damp_order);
  return modes;
}

double spectral_abscissa(const Eigen::MatrixXd& a) {
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues();
  double m = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < ev.size(); ++i) m = std::max(m, ev(i).real());
  return m;
}

}  // namespace sailcone::linear
