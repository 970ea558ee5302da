// sailcone — plots of a quasi-periodic response (api/quasi_periodic_response: a tilted control
// torque or an asymmetric body, Fig. 10): the path of the sail normal in L over the last window
// of the long simulation (the projection of the invariant torus it winds on; azimuthal view
// from the orbit normal, as the periodic and simulation path plots, with the reference marked,
// and the torus's invariant circle at whole orbits, its nodes, when the torus was found),
// and the pointing error against time over that window with the statistics of the last two
// windows and the verdict of the largest Lyapunov exponent. No equations of the paper here.
#pragma once

#include <filesystem>
#include <string>

#include "sailcone/api/quasi_periodic_response.hpp"

namespace sailcone::plot {

[[nodiscard]] std::string quasi_periodic_path_script(const QuasiPeriodicResponse& q, const std::string& title,
                                                     const std::filesystem::path& png,
                                                     const std::filesystem::path& svg);
[[nodiscard]] std::string quasi_periodic_error_script(const QuasiPeriodicResponse& q, const std::string& title,
                                                      const std::filesystem::path& png,
                                                      const std::filesystem::path& svg);
/// DIR/periodic_path.{png,svg} and DIR/periodic_error.{png,svg}: the names of the periodic
/// set, so that a config's figures are where they are whichever engine answered.
void write_quasi_periodic_plots(const QuasiPeriodicResponse& q, const std::string& title,
                                const std::filesystem::path& dir);

}  // namespace sailcone::plot
