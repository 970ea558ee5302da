// sailcone — the analysis of one design point of a trade study:
//  * the coefficients of Eqs. (17), (19), (24) and the torque ratios tau_am : tau_sm : 3 tau_gm
//    (the comparison of Sec. I);
//  * every equilibrium at the point's spin and its verdict for the damped system: closed
//    form (Eqs. 28-31, 57-64) when the sun is along the orbit normal, else the numerical
//    engine (numeric/verification);
//  * for each, the orbit effect (model/orbit_effect; raise or lower from the force);
//  * the best stable orbit-raising equilibrium without control;
//  * for a chosen type III target at cone angle beta: its spin (Eqs. 28-30), k_min (closed
//    form, control/controlled_margins) and its rate;
//  * optionally the design optimization (trade/design_optimization);
//  * off the paper's geometry, the target's response at the worst date of the season
//    (trade/season_point).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/model/coefficients.hpp"
#include "sailcone/model/orbit_effect.hpp"
#include "sailcone/trade/design_optimization.hpp"
#include "sailcone/trade/design_space.hpp"
#include "sailcone/trade/season_point.hpp"

namespace sailcone::trade {

struct EquilibriumOutcome {
  std::string id;       ///< type id with the sign of cos beta, e.g. "III.A.1-"; "numerical" for a non-paper shape
  double beta;          ///< [rad]
  double phi;           ///< [rad]
  Eigen::Vector3d n_L;  ///< [-]
  equilibria::Verdict verdict;
  model::OrbitEffect effect;
};

/// The target's robust gain over the study's uncertainty box at this point.
struct RobustOutcome {
  std::string error;  ///< why the box or the search failed here (empty otherwise)
  bool found = false;
  bool confirmed = false;                                   ///< the sampling found no violation
  double gain = 0.0;                                        ///< [N m/rad] k_robust
  double worst_pointing_error = 0.0;                        ///< [rad]
  std::vector<std::pair<std::string, double>> worst_point;  ///< the worst case, by the box's dimensions
  std::string region_note;                                  ///< set when the box was cut to the rigid bodies
};

struct TargetOutcome {
  std::string error;  ///< why the target could not be placed (empty when it was)
  std::string id;
  double beta = 0.0;        ///< [rad]
  double phi = 0.0;         ///< [rad]
  double spin_ratio = 0.0;  ///< [-] the spin that makes it an equilibrium
  double k_min = 0.0;       ///< [N m/rad]
  std::string binding;
  equilibria::Verdict verdict_without_control = equilibria::Verdict::unstable;
  model::OrbitEffect effect{};
  Eigen::Vector3d n_L = Eigen::Vector3d::Zero();  ///< [-] its sail normal
  std::optional<RobustOutcome> robust;            ///< with trade.uncertainty
};

struct DesignPointResult {
  DesignPoint point;
  model::Coefficients coefficients{};
  std::string method;  ///< "closed_form" or "numerical"
  std::string error;   ///< non-empty when the point could not be analysed
  std::vector<EquilibriumOutcome> equilibria;
  std::optional<std::size_t> best_raising;  ///< index into equilibria
  std::optional<TargetOutcome> target;
  std::optional<RaisingOptimum> optimum;
  std::optional<SeasonOutcome> season;  ///< off the paper's geometry (TradeSpec::season)
  /// The id of the stable equilibrium a map colours the point by: the best raising one, else
  /// the first stable one, else "none".
  [[nodiscard]] std::string stable_class() const;
};

[[nodiscard]] DesignPointResult evaluate_design_point(const TradeSpec& spec, std::size_t index);

}  // namespace sailcone::trade
