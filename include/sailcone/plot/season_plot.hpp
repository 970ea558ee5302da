// sailcone — the figure of `sailcone season` (api/season_analysis): against date, the sun's
// angle to the orbit normal with the eclipse fraction, the response's pointing error (mean and
// peak-to-peak), and its orbit-averaged raising rate; dates where the response is lost are
// shaded grey, dates where it is unstable (or marginal) shaded in vermillion, in every panel.
#pragma once

#include <filesystem>
#include <string>

#include "sailcone/season/season_sweep.hpp"

namespace sailcone::plot {

/// The gnuplot script that writes the figure to `png` and `svg`.
[[nodiscard]] std::string season_script(const season::SeasonAnalysis& a, const std::string& title,
                                        const std::filesystem::path& png, const std::filesystem::path& svg);

/// Writes DIR/season.png and DIR/season.svg.
void write_season_plot(const season::SeasonAnalysis& a, const std::string& title, const std::filesystem::path& dir);

}  // namespace sailcone::plot
