// sailcone — the largest Lyapunov exponent of a flow by Benettin's method (Benettin, Galgani,
// Giorgilli & Strelcyn, Meccanica 15, 1980): a companion trajectory at distance d0 is carried
// along, and after each interval the distance's growth is logged and the companion put back
// at d0 along the same direction. The mean log-growth per interval converges to the largest
// exponent. Used for quasi-periodic attitude responses (api/quasi_periodic_response), where
// no Floquet multipliers exist: a response is stable when perturbations do not grow
// exponentially (exponent <= 0 within its resolution), chaotic when they do.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

namespace sailcone::numeric {

struct LyapunovOptions {
  double separation = 1e-8;  ///< [state units] d0, the companion's distance
  int intervals = 100;       ///< [-] renormalizations (each one call of the flow)
  void validate() const;     ///< throws std::invalid_argument naming the field
};

struct LyapunovEstimate {
  double exponent;              ///< [1/interval] the mean log-growth over all intervals
  double exponent_first_half;   ///< [1/interval] over the first half: the convergence check
  std::vector<double> running;  ///< [1/interval] the running mean after each interval
  Eigen::VectorXd end_state;    ///< the reference trajectory's state after the last interval
};

/// flow(x) advances a state by one interval. project(x) (optional) maps a state back onto the
/// manifold the flow lives on (a unit quaternion), and is applied to the companion after each
/// renormalization, so that directions off the manifold (neutral for the flow) do not count.
[[nodiscard]] LyapunovEstimate largest_lyapunov_exponent(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& flow, const Eigen::VectorXd& x0,
    const LyapunovOptions& options = {},
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& project = nullptr);

}  // namespace sailcone::numeric
