// sailcone — human-readable tables for the terminal (params, equilibria, bifurcation
// summary). Same content as the JSON documents; units on every column.
#pragma once

#include <string>
#include <vector>

#include "sailcone/io/config.hpp"
#include "sailcone/numeric/verification.hpp"

namespace sailcone::io {

[[nodiscard]] std::string params_text(const Case& c);
[[nodiscard]] std::string equilibria_text(const Case& c, double spin_ratio, bool verify = false,
                                          double damping_gain = numeric::default_damping_gain);
[[nodiscard]] std::string verification_text(const numeric::VerificationTotals& t);
[[nodiscard]] std::string bifurcation_summary_text(const Case& c, const std::vector<double>& grid);

}  // namespace sailcone::io
