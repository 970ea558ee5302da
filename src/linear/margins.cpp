#include "sailcone/linear/margins.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "sailcone/internal/eigen_solvers.hpp"
#include "sailcone/linear/modal_table.hpp"

namespace sailcone::linear {

namespace {

using cd = std::complex<double>;

/// A_i: the plant with every loop but i closed.
Eigen::MatrixXd loop_matrix(const StateSpace& s, int input) {
  Eigen::MatrixXd a = s.A_open;
  for (int j = 0; j < s.B.cols(); ++j) {
    if (j != input) a -= s.B.col(j) * s.K.row(j);
  }
  return a;
}

cd siso(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, const Eigen::RowVectorXd& k, double w) {
  const Eigen::Index n = a.rows();
  const Eigen::MatrixXcd m = cd(0.0, w) * Eigen::MatrixXcd::Identity(n, n) - a.cast<cd>();
  const Eigen::VectorXcd x = m.partialPivLu().solve(b.cast<cd>());
  return k.cast<cd>() * x;
}

/// Bisection in log omega of a sign change of f between a and b, to rounding.
double refine(const std::function<double(double)>& f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < 200 && b / a > 1.0 + 4.0 * std::numeric_limits<double>::epsilon(); ++i) {
    const double m = std::sqrt(a * b);
    const double fm = f(m);
    if ((fm < 0.0) == (fa < 0.0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return std::sqrt(a * b);
}

/// Largest value of g over the grid, refined by golden-section search around it (log omega).
std::pair<double, double> peak(const std::function<double(double)>& g, const std::vector<double>& grid) {
  std::size_t best = 0;
  double best_value = -1.0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double v = g(grid[i]);
    if (v > best_value) {
      best_value = v;
      best = i;
    }
  }
  double lo = std::log(grid[best > 0 ? best - 1 : 0]);
  double hi = std::log(grid[std::min(best + 1, grid.size() - 1)]);
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = hi - r * (hi - lo);
  double x2 = lo + r * (hi - lo);
  double g1 = g(std::exp(x1));
  double g2 = g(std::exp(x2));
  for (int i = 0; i < 80; ++i) {
    if (g1 > g2) {
      hi = x2;
      x2 = x1;
      g2 = g1;
      x1 = hi - r * (hi - lo);
      g1 = g(std::exp(x1));
    } else {
      lo = x1;
      x1 = x2;
      g1 = g2;
      x2 = lo + r * (hi - lo);
      g2 = g(std::exp(x2));
    }
  }
  const double xm = 0.5 * (lo + hi);
  const double gm = g(std::exp(xm));
  if (gm >= best_value) return {gm, std::exp(xm)};
  return {best_value, grid[best]};
}

DiskMargin disk_of(double peak_value, double frequency) {
  DiskMargin d;
  d.alpha = peak_value > 0.0 ? 1.0 / peak_value : std::numeric_limits<double>::infinity();
  d.frequency = frequency;
  if (d.alpha < 2.0) {
    d.gain_low = (1.0 - d.alpha / 2.0) / (1.0 + d.alpha / 2.0);
    d.gain_high = (1.0 + d.alpha / 2.0) / (1.0 - d.alpha / 2.0);
  } else {
    d.gain_low = 0.0;
  }
  d.phase_deg = 2.0 * std::atan(d.alpha / 2.0) * 180.0 / std::numbers::pi;
  return d;
}

std::vector<double> log_grid(double lo, double hi, std::size_t per_decade) {
  const auto count = static_cast<std::size_t>(std::ceil(std::log10(hi / lo) * static_cast<double>(per_decade))) + 1;
  std::vector<double> g(count);
  for (std::size_t i = 0; i < count; ++i) {
    g[i] = lo * std::pow(hi / lo, static_cast<double>(i) / static_cast<double>(count - 1));
  }
  return g;
}

LoopMargin siso_margins(const StateSpace& s, int input, const std::vector<double>& grid) {
  LoopMargin m;
  m.input = s.inputs[static_cast<std::size_t>(input)].name;
  m.loop = s.K.row(input).norm() > 0.0;
  if (!m.loop) {
    m.disk = disk_of(0.0, 0.0);
    return m;
  }
  const Eigen::MatrixXd a = loop_matrix(s, input);
  const Eigen::VectorXd b = s.B.col(input);
  const Eigen::RowVectorXd k = s.K.row(input);
  auto l = [&](double w) { return siso(a, b, k, w); };
  auto log_gain = [&](double w) { return std::log(std::abs(l(w))); };
  auto imag_part = [&](double w) { return l(w).imag(); };

  std::vector<std::pair<double, cd>> phase_crossings;
  std::vector<std::pair<double, cd>> gain_crossings;
  double g_prev = log_gain(grid[0]);
  double i_prev = imag_part(grid[0]);
  for (std::size_t j = 1; j < grid.size(); ++j) {
    const double g = log_gain(grid[j]);
    const double im = imag_part(grid[j]);
    if ((g < 0.0) != (g_prev < 0.0)) {
      const double w = refine(log_gain, grid[j - 1], grid[j]);
      gain_crossings.emplace_back(w, l(w));
    }
    if ((im < 0.0) != (i_prev < 0.0)) {
      const double w = refine(imag_part, grid[j - 1], grid[j]);
      const cd v = l(w);
      // A sign change through a pole on the axis is no crossing.
      if (std::abs(v) < 1e12) phase_crossings.emplace_back(w, v);
    }
    g_prev = g;
    i_prev = im;
  }
  // Octave's gm_filter: crossings in [-1, 0) first (the smallest 1/|L|), else beyond -1 (the largest).
  std::optional<std::pair<double, double>> inner;
  std::optional<std::pair<double, double>> outer;
  for (const auto& [w, v] : phase_crossings) {
    const double gm = 1.0 / std::abs(v);
    if (v.real() < 0.0 && v.real() >= -1.0) {
      if (!inner || gm < inner->first) inner = std::make_pair(gm, w);
    } else if (v.real() < -1.0) {
      if (!outer || gm > outer->first) outer = std::make_pair(gm, w);
    }
  }
  if (inner) {
    m.gain_margin = inner->first;
    m.gain_margin_frequency = inner->second;
  } else if (outer) {
    m.gain_margin = outer->first;
    m.gain_margin_frequency = outer->second;
  }
  for (const auto& [w, v] : gain_crossings) {
    const double pm = 180.0 + std::arg(v) * 180.0 / std::numbers::pi;
    if (!m.phase_margin_frequency || pm < m.phase_margin_deg) {
      m.phase_margin_deg = pm;
      m.phase_margin_frequency = w;
    }
  }
  const auto [p, w] = peak([&](double x) { return std::abs(1.0 / (1.0 + l(x)) - 0.5); }, grid);
  m.disk = disk_of(p, w);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
  if (lu.isInvertible()) {
    m.dc_gain = -(k * lu.solve(b))(0);
    if (*m.dc_gain < 0.0) m.dc_gain_margin = -1.0 / *m.dc_gain;
  }
  return m;
}

}  // namespace

std::complex<double> loop_response(const StateSpace& s, int input, double omega) {
  return siso(loop_matrix(s, input), s.B.col(input), s.K.row(input), omega);
}

std::pair<double, double> frequency_range(const StateSpace& s) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = 0.0;
  for (const Eigen::MatrixXd* a : {&s.A, &s.A_open}) {
    const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(*a, false).eigenvalues();
    for (Eigen::Index i = 0; i < ev.size(); ++i) {
      const double r = std::abs(ev(i));
      if (r > 1e-9 * s.orbit_rate) {
        lo = std::min(lo, r);
        hi = std::max(hi, r);
      }
    }
  }
  if (!(hi > 0.0)) lo = hi = s.orbit_rate;
  return {1e-4 * lo, 1e4 * hi};
}

Margins loop_margins(const StateSpace& s) {
  Margins out;
  out.closed_loop_stable = spectral_abscissa(s.A) < 0.0;
  const auto [lo, hi] = frequency_range(s);
  const std::vector<double> grid = log_grid(lo, hi, 200);
  for (int i = 0; i < s.B.cols(); ++i) out.loops.push_back(siso_margins(s, i, grid));
  const Eigen::Index n = s.A.rows();
  const Eigen::Index m = s.B.cols();
  auto sigma = [&](double w) {
    const Eigen::MatrixXcd r = cd(0.0, w) * Eigen::MatrixXcd::Identity(n, n) - s.A_open.cast<cd>();
    const Eigen::MatrixXcd l = s.K.cast<cd>() * r.partialPivLu().solve(s.B.cast<cd>());
    const Eigen::MatrixXcd id = Eigen::MatrixXcd::Identity(m, m);
    const Eigen::MatrixXcd sens = (id + l).partialPivLu().inverse();
    return Eigen::JacobiSVD<Eigen::MatrixXcd>(sens - 0.5 * id).singularValues()(0);
  };
  const auto [p, w] = peak(sigma, grid);
  out.mimo = disk_of(p, w);
  return out;
}

FrequencyResponse loop_frequency_response(const StateSpace& s, std::size_t points) {
  FrequencyResponse r;
  const auto [lo, hi] = frequency_range(s);
  // The plot shows two decades either side of the eigenvalues, not the search's four.
  const double a = lo * 100.0;
  const double b = hi / 100.0;
  for (std::size_t i = 0; i < points; ++i) {
    r.omega.push_back(a * std::pow(b / a, static_cast<double>(i) / static_cast<double>(points - 1)));
  }
  for (int j = 0; j < s.B.cols(); ++j) {
    std::vector<cd> v;
    const Eigen::MatrixXd aj = loop_matrix(s, j);
    for (double w : r.omega) v.push_back(siso(aj, s.B.col(j), s.K.row(j), w));
    r.loops.push_back(std::move(v));
  }
  return r;
}

}  // namespace sailcone::linear
