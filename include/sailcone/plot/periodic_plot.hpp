// sailcone — plots of the periodic responses (api/periodic_analysis): the path of the sail
// normal in L over one period, zoomed on the responses (azimuthal view from the orbit
// normal, as the simulation's path plot, with the reference marked), and the pointing error
// against time over one period. Stable responses solid, unstable dashed.
#pragma once

#include <filesystem>
#include <string>

#include "sailcone/api/continuation.hpp"
#include "sailcone/api/periodic_analysis.hpp"

namespace sailcone::plot {

[[nodiscard]] std::string periodic_path_script(const PeriodicAnalysis& a, const std::string& title,
                                               const std::filesystem::path& png, const std::filesystem::path& svg);
[[nodiscard]] std::string periodic_error_script(const PeriodicAnalysis& a, const std::string& title,
                                                const std::filesystem::path& png, const std::filesystem::path& svg);
/// The continuation diagram: x = the parameter, y = mean pointing error [deg] (or mean beta
/// [rad] with `beta`); stable solid black, unstable dashed gray; bifurcations marked and
/// labelled. DIR/continuation.{png,svg}.
void write_continuation_plot(const ContinuationResult& r, const std::string& parameter, bool beta,
                             const std::string& title, const std::filesystem::path& dir);
/// DIR/periodic_path.{png,svg} and DIR/periodic_error.{png,svg}.
void write_periodic_plots(const PeriodicAnalysis& a, const std::string& title, const std::filesystem::path& dir);

}  // namespace sailcone::plot
