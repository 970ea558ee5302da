#include "sailcone/linear/root_locus.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "sailcone/exceptions.hpp"
#include "sailcone/internal/eigen_solvers.hpp"
#include "sailcone/linear/modal_table.hpp"

namespace sailcone::linear {

namespace {

struct Evaluation {
  bool found = false;
  OperatingPoint op;
  StateSpace model;
  Eigen::VectorXcd eigenvalues;
};

Evaluation evaluate(const sim::Plant& plant, const RootLocusOptions& o, double gain, OperatingPoint guess) {
  Evaluation e;
  const sim::Plant p = with_gain(plant, o.gain, gain, guess.omega_n);
  if (!refine_operating_point(p, guess)) return e;
  e.found = true;
  e.op = guess;
  e.model = linearize_plant(p, guess);
  e.eigenvalues = Eigen::EigenSolver<Eigen::MatrixXd>(e.model.A, false).eigenvalues();
  return e;
}

int unstable_count(const Eigen::VectorXcd& ev) {
  int c = 0;
  for (Eigen::Index i = 0; i < ev.size(); ++i) c += ev(i).real() > 0.0 ? 1 : 0;
  return c;
}

LocusPoint point_of(double gain, const Evaluation& e) {
  LocusPoint p;
  p.gain = gain;
  p.n_L = e.op.n_L;
  for (const Mode& m : modal_table(e.model)) p.eigenvalues.push_back(m.eigenvalue);
  p.least_damping_ratio = 1.0;
  p.spectral_abscissa = -std::numeric_limits<double>::infinity();
  for (const std::complex<double>& l : p.eigenvalues) {
    p.least_damping_ratio = std::min(p.least_damping_ratio, -std::cos(std::arg(l)));
    p.spectral_abscissa = std::max(p.spectral_abscissa, l.real());
  }
  return p;
}

}  // namespace

std::string_view gain_key(Gain g) {
  switch (g) {
    case Gain::spin_gain:
      return "spin_gain";
    case Gain::damping_gain:
      return "damping_gain";
    case Gain::potential_gain:
      return "potential_gain";
  }
  return "";
}

std::string_view gain_unit(Gain g) {
  switch (g) {
    case Gain::spin_gain:
      return "N m s";
    case Gain::damping_gain:
      return "N m s/rad";
    case Gain::potential_gain:
      return "N m/rad";
  }
  return "";
}

Gain parse_gain(std::string_view key, std::string_view field) {
  for (Gain g : {Gain::spin_gain, Gain::damping_gain, Gain::potential_gain}) {
    if (key == gain_key(g)) return g;
  }
  throw input_error(
      fmt::format("{}: must be one of damping_gain, potential_gain, spin_gain, got '{}'", field, key.substr(0, 200)));
}

void RootLocusOptions::validate() const {
  if (!(std::isfinite(from) && from > 0.0)) {
    throw input_error(
        fmt::format("from: must be a finite gain > 0 [{}] (the grid is logarithmic), got {}", gain_unit(gain), from));
  }
  if (!(std::isfinite(to) && to > from)) {
    throw input_error(fmt::format("to: must be a finite gain > from ({}) [{}], got {}", from, gain_unit(gain), to));
  }
  if (points < 3 || points > 100000) {
    throw input_error(fmt::format("points: must be in [3, 100000], got {}", points));
  }
}

sim::Plant with_gain(const sim::Plant& plant, Gain g, double value, double omega_n) {
  sim::Plant p = plant;
  switch (g) {
    case Gain::spin_gain:
      if (plant.controls.spin_gain <= 0.0) {
        p.controls.spin_setpoint = omega_n / (1.0 + plant.imperfections.spin_setpoint_error);
      }
      p.controls.spin_gain = value;
      break;
    case Gain::damping_gain:
      p.controls.damping_gain = value;
      break;
    case Gain::potential_gain:
      p.controls.potential_gain = value;
      break;
  }
  return p;
}

RootLocus root_locus(const sim::Plant& plant, const OperatingPoint& start, const RootLocusOptions& o) {
  o.validate();
  RootLocus out;
  out.gain = o.gain;
  switch (o.gain) {
    case Gain::spin_gain:
      out.config_gain = plant.controls.spin_gain;
      break;
    case Gain::damping_gain:
      out.config_gain = plant.controls.damping_gain;
      break;
    case Gain::potential_gain:
      out.config_gain = plant.controls.potential_gain;
      break;
  }
  std::vector<double> grid(o.points);
  for (std::size_t i = 0; i < o.points; ++i) {
    grid[i] = o.from * std::pow(o.to / o.from, static_cast<double>(i) / static_cast<double>(o.points - 1));
  }
  // Start where the config's equilibrium is: at the grid gain nearest the config's (in log).
  std::size_t first = 0;
  if (out.config_gain > 0.0) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < grid.size(); ++i) {
      const double d = std::abs(std::log(grid[i] / out.config_gain));
      if (d < best) {
        best = d;
        first = i;
      }
    }
  }
  std::vector<std::optional<Evaluation>> evals(grid.size());
  auto march = [&](std::size_t i0, int dir) {
    OperatingPoint guess = start;
    for (std::size_t i = i0; i<grid.size(); i = dir> 0 ? i + 1 : i - 1) {
      Evaluation e = evaluate(plant, o, grid[i], guess);
      if (!e.found) {
        out.end_reason = fmt::format(
            "the equilibrium was lost at {} = {:.6g} {} (Newton did not converge: a fold, or "
            "the equilibrium left the chart)",
            gain_key(o.gain), grid[i], gain_unit(o.gain));
        return;
      }
      guess = e.op;
      evals[i] = std::move(e);
      if (dir < 0 && i == 0) return;
    }
  };
  march(first, +1);
  if (first > 0) march(first - 1, -1);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (evals[i]) out.points.push_back(point_of(grid[i], *evals[i]));
  }
  for (std::size_t i = 1; i < grid.size(); ++i) {
    if (!evals[i - 1] || !evals[i]) continue;
    const int below = unstable_count(evals[i - 1]->eigenvalues);
    const int above = unstable_count(evals[i]->eigenvalues);
    if (below == above) continue;
    double a = grid[i - 1];
    double b = grid[i];
    OperatingPoint guess = evals[i - 1]->op;
    while (b / a > 1.0 + 1e-10) {
      const double m = std::sqrt(a * b);
      const Evaluation e = evaluate(plant, o, m, guess);
      if (!e.found) break;
      if (unstable_count(e.eigenvalues) == below) {
        a = m;
        guess = e.op;
      } else {
        b = m;
      }
    }
    Crossing c;
    c.gain = std::sqrt(a * b);
    c.unstable_below = below;
    c.unstable_above = above;
    const Evaluation e = evaluate(plant, o, c.gain, guess);
    if (e.found) {
      Eigen::Index k = 0;
      e.eigenvalues.real().cwiseAbs().minCoeff(&k);
      c.frequency = std::abs(e.eigenvalues(k).imag());
      c.kind = c.frequency > 1e-6 * std::abs(e.eigenvalues(k)) + 1e-12 * e.model.orbit_rate ? "hopf" : "real";
    } else {
      c.kind = "real";
    }
    out.crossings.push_back(c);
  }
  return out;
}

}  // namespace sailcone::linear
