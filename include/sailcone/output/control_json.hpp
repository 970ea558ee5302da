// sailcone — JSON documents of the control analyses (sailcone.min_gain, schema version 1):
// the target, k_min by each method, the global picture at the chosen gain, the unique-
// stability gain search, the robust gain, and k_min along the branches. Every document
// states the gain convention (control/potential_control.hpp, docs/corrections.md §9).
#pragma once

#include <optional>
#include <vector>

#include "sailcone/api/min_gain_analysis.hpp"
#include "sailcone/output/json_output.hpp"

namespace sailcone::output {

[[nodiscard]] ojson min_gain_document(const Case& c, const MinGainAnalysis& r);
[[nodiscard]] ojson branch_gain_document(const Case& c, const std::vector<control::BranchGainCurve>& curves);
[[nodiscard]] std::string min_gain_text(const Case& c, const MinGainAnalysis& r);

}  // namespace sailcone::output
