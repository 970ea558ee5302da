// sailcone — the figure of a Monte Carlo study (Sec. V.D's robustness question over many
// draws): empirical distribution functions, over the runs, of the final pointing error (with
// the study's target tolerance), the orbit after which each run stays within each settle
// tolerance (runs that never settle keep the curve below 1), the peak control torque
// (Eqs. 65, 66, 70) and the steady pointing error, with the median and 95th percentile marked.
#pragma once

#include <filesystem>
#include <string>

#include "sailcone/api/simulation_run.hpp"

namespace sailcone::plot {

/// `title`: the study's name under the figure's title (may be empty).
[[nodiscard]] std::string monte_carlo_plot_script(const MonteCarloRun& r, const std::string& title,
                                                  const std::filesystem::path& png, const std::filesystem::path& svg);

void write_monte_carlo_plot(const MonteCarloRun& r, const std::string& title, const std::filesystem::path& png,
                            const std::filesystem::path& svg);

}  // namespace sailcone::plot
