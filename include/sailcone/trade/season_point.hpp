// sailcone — the season of one trade point off the paper's geometry (an eccentric orbit, or one
// placed among the seasons): the worst date of the season, the orbit-periodic response of the
// target there and its figures, for the summary's worst-season ranking (issue "mission geometry").
//  * The worst date: over trade.season's dates (default the point's epoch and a year on, daily),
//    the largest sun angle to the orbit normal (astro/mission_orbit), ties to the larger eclipse
//    fraction: the largest departure from the paper's s = o, about which the target is an
//    equilibrium. An eccentric orbit that is not placed has its sun on the normal: one "date".
//  * The controls: the target's closed-form spin (Eqs. 28-30, on the circle of the same a) with
//    the spin control (65) at `spin_gain`, the study's damping gain (66), and the potential
//    control (70) toward the target at gain_factor x k_min.
//  * The response: the target equilibrium of the circle continued in the perturbation size
//    (periodic/perturbation_continuation) to the worst date's sun, eccentricity and shadow; its pointing error
//    from the target, Floquet verdict and orbit-averaged raising rate (periodic/perturbation_continuation).
#pragma once

#include <string>

#include "sailcone/model/coefficients.hpp"
#include "sailcone/trade/design_space.hpp"

namespace sailcone::trade {

struct TargetOutcome;

struct SeasonOutcome {
  std::string error;                         ///< why there is no analysis (no target, ...); empty otherwise
  std::string worst_date;                    ///< ISO 8601 UTC; empty for an unplaced orbit
  double sun_angle_to_orbit_normal = 0.0;    ///< [rad] there
  double eclipse_fraction = 0.0;             ///< [-] there
  double potential_gain = 0.0;               ///< [N m/rad] k_n used
  bool found = false;                        ///< the target's response was continued to the worst date
  std::string reason;                        ///< when not found
  double pointing_error_mean = 0.0;          ///< [rad]
  double pointing_error_peak_to_peak = 0.0;  ///< [rad]
  bool stable = false;
  std::string verdict;
  double max_multiplier_modulus = 0.0;  ///< [-]
  double raise_rate_km_per_day = 0.0;   ///< [km/day]
};

[[nodiscard]] SeasonOutcome worst_season(const TradeSpec& spec, const DesignPoint& point, const model::Coefficients& k,
                                         const TargetOutcome& target);

}  // namespace sailcone::trade
