#include "sailcone/equilibria/bifurcation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sailcone/equilibria/closed_form.hpp"
#include "sailcone/equilibria/stability.hpp"

namespace sailcone::equilibria {

std::vector<double> spin_ratio_grid(double lo, double hi, std::size_t points) {
  std::vector<double> grid(points);
  const double span = hi - lo;
  for (std::size_t i = 0; i < points; ++i) {
    // Endpoints exact; interior points from the index, not by accumulation.
    grid[i] = (i + 1 == points) ? hi : lo + span * (static_cast<double>(i) / static_cast<double>(points - 1));
  }
  if (lo < 0.0 && hi > 0.0) {
    const double step = span / static_cast<double>(points - 1);
    auto it = std::min_element(grid.begin(), grid.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
    if (std::abs(*it) <= 1e-9 * step) {
      *it = 0.0;
    } else {
      grid.insert(std::upper_bound(grid.begin(), grid.end(), 0.0), 0.0);
    }
  }
  return grid;
}

std::vector<Branch> type_iii_branches(const model::Coefficients& k) {
  std::vector<Branch> out;
  for (EquilibriumType t : {EquilibriumType::iii_a_1, EquilibriumType::iii_a_2, EquilibriumType::iii_b_plus,
                            EquilibriumType::iii_b_minus}) {
    for (int sign : {+1, -1}) {
      Branch b{};
      b.type = t;
      b.cos_beta_sign = sign;
      b.end_equation = branch_end_equation(t, sign);
      b.stiffness = branch_stiffness(k, t, sign);
      b.end_spin = branch_end_spin(k, t, sign);
      b.spin_lo = std::min(0.0, b.end_spin);
      b.spin_hi = std::max(0.0, b.end_spin);
      b.degenerate = b.stiffness == 0.0;
      b.type_ii_partner = type_ii_partner(t);
      b.margins = closed_form_margins(k, t, sign, 0.0);
      out.push_back(b);
    }
  }
  return out;
}

TypeIThresholds type_i_thresholds(const model::Coefficients& k) {
  // 57a/57b and 58a/58b are affine in omega_no with slope +-omega_o I_n.
  const double scale = k.orbit_rate * k.inertia_normal;
  const double am = k.tau_am, sm = k.tau_sm, gm3 = 3.0 * k.tau_gm();
  const double st = k.orbit_rate * k.orbit_rate * k.inertia_transverse;
  TypeIThresholds th{};
  const double a57 = (am - sm + st) / scale;
  const double b57 = (st - sm - gm3) / scale;
  th.i_a_stable_above = std::max(a57, b57);
  th.i_a_binding = a57 >= b57 ? "57a" : "57b";
  const double a58 = (-am - sm - st) / scale;
  const double b58 = (gm3 - sm - st) / scale;
  th.i_b_stable_below = std::min(a58, b58);
  th.i_b_binding = a58 <= b58 ? "58a" : "58b";
  return th;
}

ExistenceRange type_iii_existence_range(const model::Coefficients& k) {
  ExistenceRange r{0.0, 0.0};
  for (const Branch& b : type_iii_branches(k)) {
    if (b.degenerate) continue;
    r.max_spin = std::max(r.max_spin, b.spin_hi);
    r.min_spin = std::min(r.min_spin, b.spin_lo);
  }
  return r;
}

}  // namespace sailcone::equilibria
