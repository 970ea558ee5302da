// sailcone — the figures of `sailcone root-locus` and `sailcone linearize`
// (api/linear_analysis):
//  * root_locus.{png,svg}: the s-plane (Re, Im of the eigenvalues in units of omega_o), each
//    eigenvalue coloured by log10 of the gain (viridis), the imaginary axis (the stability
//    boundary) drawn, the config's gain and each crossing marked; below it the damping ratio
//    of the least-damped mode against the gain, with the crossings and the config's gain;
//  * bode.{png,svg}: the loop transfer of each closed loop of the primary equilibrium (every
//    other loop closed, linear/margins): magnitude [dB] and phase [deg] against frequency
//    [rad/s], with 0 dB and -180 deg drawn and the crossovers marked.
#pragma once

#include <filesystem>
#include <string>

#include "sailcone/api/linear_analysis.hpp"

namespace sailcone::plot {

[[nodiscard]] std::string root_locus_script(const RootLocusAnalysis& a, const std::string& title,
                                            const std::filesystem::path& png, const std::filesystem::path& svg);
/// DIR/root_locus.{png,svg}.
void write_root_locus_plot(const RootLocusAnalysis& a, const std::string& title, const std::filesystem::path& dir);

[[nodiscard]] std::string bode_script(const LinearEquilibrium& e, const std::string& title,
                                      const std::filesystem::path& png, const std::filesystem::path& svg);
/// DIR/bode.{png,svg} for the equilibrium e (a stable one, with margins).
void write_bode_plot(const LinearEquilibrium& e, const std::string& title, const std::filesystem::path& dir);

}  // namespace sailcone::plot
