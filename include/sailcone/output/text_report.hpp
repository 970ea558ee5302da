// sailcone — human-readable tables for the terminal (params, equilibria, bifurcation
// summary). Same content as the JSON documents; units on every column.
#pragma once

#include <string>
#include <vector>

#include "sailcone/api/bifurcation_sweep.hpp"
#include "sailcone/api/spin_analysis.hpp"
#include "sailcone/api/verification_run.hpp"
#include "sailcone/model/case.hpp"

namespace sailcone::output {

[[nodiscard]] std::string params_text(const Case& c);
[[nodiscard]] std::string equilibria_text(const Case& c, const SpinAnalysis& a);
[[nodiscard]] std::string verification_text(const numeric::VerificationTotals& t);
/// What `sailcone verify` prints: the totals, each disagreement as its reproducing JSON, and the
/// verdict line.
[[nodiscard]] std::string verification_summary_text(const VerificationResult& r);
/// The closed-form branches of a bifurcation sweep (requires result.closed_form).
/// What `sailcone bifurcation` prints: the closed forms' branches, ends and thresholds, or (where
/// they do not apply) one line naming why and the numerical engine's grid.
[[nodiscard]] std::string bifurcation_summary_text(const Case& c, const BifurcationResult& result);

}  // namespace sailcone::output
