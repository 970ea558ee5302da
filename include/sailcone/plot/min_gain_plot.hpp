// sailcone — minimum stabilizing potential gain along the branches of equilibria (Sec. V.C):
// k_min (torque gain k_n of Eq. 70, log scale) against omega_no/omega_o for every branch on
// one plot, and against the cone angle beta for the orbit-raising branches (in-plane solar
// thrust along +v, model/solar_force). Where k_min = 0 (stable without control, Eqs. 57-64
// hold) a branch cannot sit on a log axis: it is drawn in a strip under the axis, in its own
// colour and dash. The chosen target is marked with its k_min.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sailcone/control/min_gain.hpp"

namespace sailcone::plot {

enum class GainAbscissa { spin_ratio, cone_angle };

/// The target of a min-gain analysis, where the plots mark it.
struct MinGainPlotTarget {
  std::string label;  ///< e.g. "III.A.2+" or "target"
  double spin_ratio;  ///< [-] omega_no / omega_o at which it is an equilibrium
  double beta;        ///< [rad]
  double k_min;       ///< [N m/rad]; 0 when stable without control
};

/// The target as the plots mark it, from a min-gain result: its signed id ("target" for a
/// point of no paper type), the spin ratio that makes it an equilibrium, its cone angle, k_min.
[[nodiscard]] MinGainPlotTarget min_gain_plot_target(const control::MinGainResult& r, double orbit_rate);

struct MinGainPlotOptions {
  std::optional<MinGainPlotTarget> target;
  std::string title;  ///< the case's name under the title; may be empty
};

[[nodiscard]] std::string min_gain_plot_script(const std::vector<control::BranchGainCurve>& curves, GainAbscissa x,
                                               const MinGainPlotOptions& options, const std::filesystem::path& png,
                                               const std::filesystem::path& svg);

void write_min_gain_plot(const std::vector<control::BranchGainCurve>& curves, GainAbscissa x,
                         const MinGainPlotOptions& options, const std::filesystem::path& png,
                         const std::filesystem::path& svg);

}  // namespace sailcone::plot
