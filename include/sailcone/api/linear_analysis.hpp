// sailcone façade — linear analysis for control design (`sailcone linearize`, `root-locus`):
//  * autonomous case (sun on the normal, circular orbit, constant density): every equilibrium
//    of the controlled system at the spin (the numerical engine, numeric/verification, Eqs.
//    28-31 and 70, then Newton with the misalignment), each with its linear model
//    (linear/state_space), modal table (linear/modal_table) and, where stable, the loop
//    margins (linear/margins); on a kink one model per one-sided branch;
//  * forced case (sun off the normal, eccentric or varying density): the periodic responses
//    (api/periodic_analysis), each with its monodromy matrix and Floquet table, so the forced
//    case reads like the autonomous one;
//  * the root locus of one equilibrium in one gain (linear/root_locus).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "sailcone/api/periodic_analysis.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/linear/margins.hpp"
#include "sailcone/linear/modal_table.hpp"
#include "sailcone/linear/root_locus.hpp"
#include "sailcone/linear/state_space.hpp"

namespace sailcone {

struct LinearizeOptions {
  /// [-] omega_n / omega_o at which to take the equilibria; none: the spin set point (spin
  /// control on) or simulation.initial.spin_ratio. With the spin control on, the set point is
  /// moved so that the spin is this.
  std::optional<double> spin_ratio;
  /// An equilibrium id ("III.A.2+"): only that one; none: every equilibrium.
  std::optional<std::string> target;
  bool margins = true;               ///< loop margins at each stable equilibrium
  PeriodicAnalysisOptions periodic;  ///< the forced case's responses
  void validate() const;             ///< throws std::invalid_argument naming the field
};

struct LinearEquilibrium {
  std::string id;      ///< "III.A.2+", or "equilibrium at beta = ..., phi = ..."
  std::string branch;  ///< on a kink: which one-sided branch ("n.v > 0 side"); else ""
  double beta = 0.0;   ///< [rad]
  double phi = 0.0;    ///< [rad]
  linear::StateSpace model;
  std::vector<linear::Mode> modes;
  equilibria::Verdict verdict = equilibria::Verdict::marginal;  ///< from the eigenvalues of A
  std::optional<linear::Margins> margins;                       ///< at a stable equilibrium
  bool control_target = false;  ///< at the control potential's target (within 1e-3 rad: the potential moves it)
};

struct LinearResponse {
  std::size_t index = 0;                 ///< in `sailcone periodic`'s periodic_orbits
  std::optional<std::string> continues;  ///< the unperturbed equilibrium it continues
  periodic::PeriodicOrbit orbit;         ///< with its monodromy matrix and multipliers
  std::vector<linear::Mode> modes;       ///< the Floquet table
};

struct LinearAnalysis {
  bool autonomous = true;
  double omega_n = 0.0;                       ///< [rad/s] the spin of the equilibria
  double orbit_rate = 0.0;                    ///< [rad/s]
  std::vector<LinearEquilibrium> equilibria;  ///< autonomous case
  std::vector<LinearResponse> responses;      ///< forced case
  std::vector<LostResponse> lost;             ///< forced case: starts the continuation lost
  std::optional<std::size_t> primary;  ///< the MAT-file's top level: the one nearest the control target, else the first
};

/// Throws std::invalid_argument naming the field (`target` with the ids that exist when it
/// is not found) or the config key.
[[nodiscard]] LinearAnalysis linearize(const config::SimulationSpec& spec, const LinearizeOptions& options = {});

struct RootLocusRequest {
  linear::RootLocusOptions locus;
  /// The equilibrium to follow; none: the one at the control potential's target, else refused.
  std::optional<std::string> target;
  std::optional<double> spin_ratio;  ///< as LinearizeOptions::spin_ratio
  void validate() const { locus.validate(); }
};

struct RootLocusAnalysis {
  std::string target;       ///< the equilibrium's id
  double omega_n = 0.0;     ///< [rad/s]
  double orbit_rate = 0.0;  ///< [rad/s]
  linear::RootLocus locus;
};

[[nodiscard]] RootLocusAnalysis root_locus(const config::SimulationSpec& spec, const RootLocusRequest& request);

}  // namespace sailcone
