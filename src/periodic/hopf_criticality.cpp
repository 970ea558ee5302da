#include "sailcone/periodic/hopf_criticality.hpp"

#include <cmath>

#include "sailcone/numeric/lyapunov_coefficient.hpp"
#include "sailcone/periodic/equilibrium_chart.hpp"

namespace sailcone::periodic {

std::optional<HopfCriticality> hopf_criticality(const sim::Plant& plant, const ReducedState& near) {
  const ForcedSystem sys(plant);
  if (!sys.autonomous()) return std::nullopt;
  const auto n0 = equilibrium_near(sys, near.n_L, near.omega_n);
  if (!n0) return std::nullopt;
  const EquilibriumChart chart(sys, *n0, near.omega_n);
  const numeric::VectorField g = [&chart](const Eigen::VectorXd& y) {
    return Eigen::VectorXd(chart.field(Eigen::Vector4d(y)));
  };
  const auto c = numeric::first_lyapunov_coefficient(g, 4, 1e-3);
  if (!c) return std::nullopt;
  const double w_o = sys.coefficients().orbit_rate;
  HopfCriticality out{c->frequency * w_o, c->real_part * w_o, c->lyapunov_coefficient, ""};
  out.criticality = std::abs(out.lyapunov_coefficient) < 1e-6
                        ? "degenerate"
                        : (out.lyapunov_coefficient < 0.0 ? "supercritical" : "subcritical");
  return out;
}

}  // namespace sailcone::periodic
