// sailcone — the public API in one include. Lawrence & Whorton, "Solar Sail Dynamics and
// Coning Control in Circular Orbits" (J. Guidance, Control, and Dynamics): equilibria of
// the spinning sail's normal (Eqs. 25-31), their stability (33-64), the control potential
// and its least stabilizing gain (65-70), attitude simulation (Figs. 5-11) and trade studies.
//
// Every job is one function from a case and an options struct to a result struct:
//   sailcone::paper_example(), sailcone::load_case(path)            cases
//   sailcone::analyze_spin(case, spin_ratio, SpinOptions)            -> SpinAnalysis
//   sailcone::bifurcation(case, BifurcationOptions)                  -> BifurcationResult
//   sailcone::verify(case, VerifyOptions)                            -> VerificationResult
//   sailcone::min_gain(case, MinGainOptions)                         -> MinGainAnalysis
//   sailcone::robust_gain(case, analysis, RobustGainOptions)         adds the robust gain
//   sailcone::simulate(spec), sailcone::monte_carlo(spec, options)   -> SimulationResult, MonteCarloRun
//   sailcone::jobs::trade_study(config, TradeStudyOptions)           -> TradeStudyResult (writes DIR)
//   sailcone::periodic_responses(spec, PeriodicAnalysisOptions)      -> PeriodicAnalysis
//   sailcone::continue_response(document, ContinuationOptions)       -> ContinuationResult
//   sailcone::minimum_damping_gain(document, MinDampingOptions)      -> MinDampingResult
//   sailcone::season_sweep(spec, SeasonOptions)                      -> SeasonAnalysis
// Options have validate() (throws std::invalid_argument naming the field, the range and the
// value) and is_valid(). SI units and radians throughout; spins as omega_no/omega_o.
#pragma once

#include "sailcone/api/bifurcation_curves.hpp"
#include "sailcone/api/bifurcation_sweep.hpp"
#include "sailcone/api/cases.hpp"
#include "sailcone/api/continuation.hpp"
#include "sailcone/api/equilibrium_table.hpp"
#include "sailcone/api/method.hpp"
#include "sailcone/api/min_damping.hpp"
#include "sailcone/api/min_gain_analysis.hpp"
#include "sailcone/api/periodic_analysis.hpp"
#include "sailcone/api/season_analysis.hpp"
#include "sailcone/api/simulation_run.hpp"
#include "sailcone/api/spin_analysis.hpp"
#include "sailcone/api/verification_run.hpp"
#include "sailcone/config/case_config.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/config/trade_config.hpp"
#include "sailcone/config/uncertainty_config.hpp"
#include "sailcone/jobs/trade_study.hpp"
#include "sailcone/version.hpp"
