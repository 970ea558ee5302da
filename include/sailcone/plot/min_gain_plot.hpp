// sailcone — minimum stabilizing potential gain along the branches of equilibria (Sec. V.C):
// k_min (torque gain k_n of Eq. 70, log scale) against omega_no/omega_o for every branch on
// one plot, and against the cone angle beta for the orbit-raising branches (in-plane solar
// thrust along +v, model/solar_force). Points where k_min = 0 (stable without control) cannot
// sit on a log axis and are listed in the key instead.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sailcone/control/min_gain.hpp"

namespace sailcone::plot {

enum class GainAbscissa { spin_ratio, cone_angle };

[[nodiscard]] std::string min_gain_plot_script(const std::vector<control::BranchGainCurve>& curves,
                                               GainAbscissa x, const std::filesystem::path& png,
                                               const std::filesystem::path& svg);

void write_min_gain_plot(const std::vector<control::BranchGainCurve>& curves, GainAbscissa x,
                         const std::filesystem::path& png, const std::filesystem::path& svg);

}  // namespace sailcone::plot
