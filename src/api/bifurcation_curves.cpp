#include "sailcone/api/bifurcation_curves.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "sailcone/equilibria/stability.hpp"
#include "sailcone/exceptions.hpp"

namespace sailcone {

namespace {

using equilibria::EquilibriumType;
using equilibria::Verdict;

/// Every stride-th grid point, the last, and 0 when inside: a 10^7-point sweep drawn with
/// a few thousand samples keeps its range and its zero-spin point.
std::vector<double> decimate(const std::vector<double>& grid, std::size_t max_samples) {
  if (grid.size() <= max_samples) return grid;
  std::vector<double> out;
  const std::size_t stride = (grid.size() + max_samples - 2) / (max_samples - 1);
  for (std::size_t i = 0; i < grid.size(); i += stride) out.push_back(grid[i]);
  if (out.back() != grid.back()) out.push_back(grid.back());
  if (grid.front() < 0.0 && grid.back() > 0.0) out.push_back(0.0);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void sort_unique(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

/// Cuts the samples into pieces by the verdict at each interval's midpoint.
std::vector<CurvePiece> pieces_of(const model::Coefficients& k, EquilibriumType type, int sign,
                                  const std::vector<double>& xs, const std::vector<double>& ys) {
  std::vector<CurvePiece> out;
  CurvePiece current{false, {}, {}};
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const double mid = 0.5 * (xs[i] + xs[i + 1]) * k.orbit_rate;
    const bool stable = equilibria::closed_form_margins(k, type, sign, mid).verdict == Verdict::stable;
    if (current.spin_ratio.empty() || stable != current.stable) {
      if (!current.spin_ratio.empty()) out.push_back(current);
      current = CurvePiece{stable, {xs[i]}, {ys[i]}};
    }
    current.spin_ratio.push_back(xs[i + 1]);
    current.cos_beta.push_back(ys[i + 1]);
  }
  if (current.spin_ratio.size() > 1) out.push_back(current);
  return out;
}

}  // namespace

double BranchCurve::cos_beta_at(double spin_ratio) const {
  if (stiffness == 0.0) return cos_beta_sign;
  // Eqs. (28)-(30): cos b = omega_no omega_o I_n / K, with omega_no = spin_ratio omega_o.
  return spin_ratio * orbit_rate * orbit_rate * inertia_normal / stiffness;
}

BifurcationCurves bifurcation_curves(const BifurcationResult& r, std::size_t max_samples) {
  if (!r.closed_form || r.source == nullptr) {
    throw input_error("closed_form: the sweep has no closed-form branches (numerical engine only)");
  }
  if (max_samples < 2) throw input_error(fmt::format("max_samples: must be >= 2, got {}", max_samples));
  const model::Coefficients& k = r.source->coefficients;
  const std::vector<double>& grid = r.spin_ratios;
  BifurcationCurves out;
  out.spin_ratio_min = grid.front();
  out.spin_ratio_max = grid.back();
  const std::vector<double> xs = decimate(grid, max_samples);
  auto inside = [&](double x) { return x >= out.spin_ratio_min && x <= out.spin_ratio_max; };

  const auto& th = r.closed_form->type_i_thresholds;
  for (const auto& [type, sign] : {std::pair{EquilibriumType::i_a, +1}, std::pair{EquilibriumType::i_b, -1}}) {
    BranchCurve b{
        type,  sign,        {}, out.spin_ratio_min, out.spin_ratio_max, std::numeric_limits<double>::quiet_NaN(),
        false, std::nullopt};
    b.orbit_rate = k.orbit_rate;
    b.inertia_normal = k.inertia_normal;
    const double t = (sign > 0 ? th.i_a_stable_above : th.i_b_stable_below) / k.orbit_rate;
    std::vector<double> bx = xs;
    if (inside(t)) {
      bx.push_back(t);
      b.threshold_spin_ratio = t;
    }
    sort_unique(bx);
    b.pieces = pieces_of(k, type, sign, bx, std::vector<double>(bx.size(), static_cast<double>(sign)));
    out.branches.push_back(std::move(b));
  }

  for (const equilibria::Branch& br : r.closed_form->branches) {
    if (br.degenerate || !(br.spin_lo < br.spin_hi)) continue;
    BranchCurve b{
        br.type, br.cos_beta_sign, {}, br.spin_lo / k.orbit_rate, br.spin_hi / k.orbit_rate, br.end_spin / k.orbit_rate,
        false,   std::nullopt};
    b.orbit_rate = k.orbit_rate;
    b.inertia_normal = k.inertia_normal;
    b.stiffness = br.stiffness;
    std::vector<double> bx;
    for (double x : {b.spin_ratio_lo, b.spin_ratio_hi}) {
      if (inside(x)) bx.push_back(x);
    }
    for (double x : xs) {
      if (x > b.spin_ratio_lo && x < b.spin_ratio_hi) bx.push_back(x);
    }
    if (bx.size() < 2) continue;  // the branch does not reach into the range
    sort_unique(bx);
    std::vector<double> by;
    by.reserve(bx.size());
    for (double x : bx) by.push_back(b.cos_beta_at(x));
    b.pieces = pieces_of(k, br.type, br.cos_beta_sign, bx, by);
    b.end_inside = inside(b.end_spin_ratio);
    out.branches.push_back(std::move(b));
  }

  out.zero_spin_inside = inside(0.0);
  auto ii_stable = [&](EquilibriumType t) {
    return equilibria::closed_form_margins(k, t, 0, 0.0).verdict == Verdict::stable;
  };
  out.ii_a_1_stable = ii_stable(EquilibriumType::ii_a_1);
  out.ii_a_2_stable = ii_stable(EquilibriumType::ii_a_2);
  out.ii_b_stable = ii_stable(EquilibriumType::ii_b_nadir);
  return out;
}

}  // namespace sailcone
