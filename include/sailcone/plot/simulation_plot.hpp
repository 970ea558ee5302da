// sailcone — plots of a simulated run (Figs. 5-11 of the paper): the path of the sail normal in
// L (an azimuthal view from the orbit normal, radius beta and angle phi, zoomed on the motion
// with the full sphere in an inset, or the full sphere alone), the pointing error from the
// metrics' reference against time with the settle tolerances and the steady window (the
// quantity Figs. 8-10 discuss), and the environmental torques (Eqs. 17, 19, 21) and control
// torques (Eqs. 65, 66, 70) against time, the control total being the one the metrics report.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sailcone/sim/metrics.hpp"
#include "sailcone/sim/simulator.hpp"

namespace sailcone::plot {

enum class PathView {
  zoom,  ///< the motion filling the frame (degrees), the full sphere in an inset
  full,  ///< the whole sphere (beta from 0 to pi)
};

struct SimulationPlotOptions {
  Eigen::Vector3d reference_L{0.0, 0.0, 1.0};  ///< [-] target orientation the error is measured from
  std::vector<double> tolerances;              ///< [rad] settle tolerances drawn on the error plot
  double steady_window_orbits = 2.0;           ///< [orbits] the last orbits the steady figures cover
  PathView path_view = PathView::zoom;
  bool log_scale = false;  ///< torques on a logarithmic axis (and the pointing error, whatever linear_error says)
  /// The pointing error on a linear axis. Off by default: linear from the start's 160 deg, the
  /// fraction-of-a-degree tolerances are squashed onto the axis.
  bool linear_error = false;
};

/// The plot options that show what the metrics measured (reference, tolerances, window).
[[nodiscard]] SimulationPlotOptions simulation_plot_options(const sim::MetricsOptions& metrics);

[[nodiscard]] std::string path_plot_script(const sim::Trajectory& tr, const std::string& title,
                                           const SimulationPlotOptions& options, const std::filesystem::path& png,
                                           const std::filesystem::path& svg);
[[nodiscard]] std::string pointing_error_plot_script(const sim::Trajectory& tr, const std::string& title,
                                                     const SimulationPlotOptions& options,
                                                     const std::filesystem::path& png,
                                                     const std::filesystem::path& svg);
[[nodiscard]] std::string torque_plot_script(const sim::Trajectory& tr, const std::string& title,
                                             const SimulationPlotOptions& options, const std::filesystem::path& png,
                                             const std::filesystem::path& svg);
/// path, pointing_error and torques, each as .png and .svg, in `dir`.
void write_simulation_plots(const sim::Trajectory& tr, const std::string& title, const SimulationPlotOptions& options,
                            const std::filesystem::path& dir);

}  // namespace sailcone::plot
