#include "sailcone/api/equilibrium_table.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <sys/mman.h>

#include "sailcone/equilibria/closed_form.hpp"
#include "sailcone/exceptions.hpp"

namespace sailcone {

namespace {

/// Reserves room for n elements and asks the kernel to back it with huge pages when it can
/// (transparent huge pages in `madvise` mode): a 10^6-spin table fills ~240 MB, and on
/// virtual machines faulting that in 4 kB pages costs several times the analysis itself.
template <class T>
void reserve_large(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
#ifdef MADV_HUGEPAGE
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t end = begin + n * sizeof(T);
  const std::uintptr_t lo = (begin + huge - 1) & ~(huge - 1);
  const std::uintptr_t hi = end & ~(huge - 1);
  if (hi > lo) (void)::madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);  // advice only
#endif
}

void add_row(EquilibriumTable& t, std::size_t i, double spin_ratio, int type, int sign, double beta, double phi,
             const Eigen::Vector3d& n, double m0, double m1, bool stable) {
  t.spin_index.push_back(static_cast<std::uint32_t>(i));
  t.spin_ratio.push_back(spin_ratio);
  t.type.push_back(static_cast<std::int8_t>(type));
  t.cos_beta_sign.push_back(static_cast<std::int8_t>(sign));
  t.beta.push_back(beta);
  t.phi.push_back(phi);
  t.n_L.insert(t.n_L.end(), {n.x(), n.y(), n.z()});
  t.margins.insert(t.margins.end(), {m0, m1});
  t.stable.push_back(stable ? 1 : 0);
}

}  // namespace

EquilibriumTable equilibrium_table(const Case& c, std::span<const double> spin_ratios, const SpinOptions& options) {
  options.validate();
  if (spin_ratios.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw input_error(fmt::format("spin_ratios: at most {} spins, got {}", std::numeric_limits<std::uint32_t>::max(),
                                  spin_ratios.size()));
  }
  for (std::size_t i = 0; i < spin_ratios.size(); ++i) {
    if (!std::isfinite(spin_ratios[i])) {
      throw input_error(
          fmt::format("spin_ratios[{}]: must be a finite number (omega_no/omega_o), got {}", i, spin_ratios[i]));
    }
  }
  EquilibriumTable t;
  t.method = choose_method(c);
  t.spins = spin_ratios.size();
  const model::Coefficients& k = c.coefficients;
  const std::size_t guess = 6 * spin_ratios.size();
  reserve_large(t.spin_index, guess);
  reserve_large(t.spin_ratio, guess);
  reserve_large(t.type, guess);
  reserve_large(t.cos_beta_sign, guess);
  reserve_large(t.beta, guess);
  reserve_large(t.phi, guess);
  reserve_large(t.n_L, 3 * guess);
  reserve_large(t.margins, 2 * guess);
  reserve_large(t.stable, guess);
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < spin_ratios.size(); ++i) {
    const double w = spin_ratios[i];
    if (t.method.closed_form()) {
      // The rows analyze_spin() would give, without its per-equilibrium objects.
      for (const auto& e : equilibria::closed_form_equilibria(k, w * k.orbit_rate)) {
        add_row(t, i, w, static_cast<int>(e.type), e.cos_beta_sign, e.beta, e.phi, e.n_L, e.margins.conditions[0].value,
                e.margins.conditions[1].value, e.margins.verdict == equilibria::Verdict::stable);
      }
    } else {
      for (const Equilibrium& e : analyze_spin(c, w, options).equilibria) {
        add_row(t, i, w, e.type ? static_cast<int>(*e.type) : -1, e.cos_beta_sign, e.beta, e.phi, e.n_L, nan, nan,
                e.stable());
      }
    }
  }
  return t;
}

}  // namespace sailcone
