// sailcone — plots of a simulated run: the path of the sail normal in L (an azimuthal view
// from the orbit normal: radius beta, angle phi; start and end marked; Figs. 5-8 and 10), and
// the environmental and control torque magnitudes against time (Figs. 9 and 11).
#pragma once

#include <filesystem>
#include <string>

#include "sailcone/sim/simulator.hpp"

namespace sailcone::plot {

[[nodiscard]] std::string path_plot_script(const sim::Trajectory& tr, const std::string& title,
                                           const std::filesystem::path& png, const std::filesystem::path& svg);
[[nodiscard]] std::string torque_plot_script(const sim::Trajectory& tr, const std::string& title,
                                             const std::filesystem::path& png, const std::filesystem::path& svg);
void write_simulation_plots(const sim::Trajectory& tr, const std::string& title, const std::filesystem::path& dir);

}  // namespace sailcone::plot
