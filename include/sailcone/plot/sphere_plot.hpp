// sailcone — the equilibrium sphere (Fig. 3 of the paper): the unit sphere of sail normals in
// L, drawn orthographically from the orbit normal o and from the velocity v, with the loci on
// which type III equilibria can lie (III.A.1: phi = 0, III.A.2: phi = pi, the two halves of the
// v-o great circle; III.B: phi = +-pi/2, the r-o great circle; Sec. III.B), the type I (+-o),
// II.A (+-v) and II.B (+-r) points, and the equilibria that exist at one spin (Eqs. 28-31),
// each marked stable or unstable for the damped system (Eqs. 57-64, or the eigenvalues).
#pragma once

#include <filesystem>
#include <string>

#include <Eigen/Core>

#include "sailcone/api/spin_analysis.hpp"
#include "sailcone/model/case.hpp"

namespace sailcone::plot {

enum class SphereView {
  from_orbit_normal,  ///< looking down -o: right = +v, up = -r
  from_velocity,      ///< looking down -v: right = -r, up = +o
};

/// Screen coordinates (x right, y up) and depth (> 0: on the hemisphere facing the viewer) of a
/// direction given in L components (r, v, o).
[[nodiscard]] Eigen::Vector3d sphere_projection(const Eigen::Vector3d& n_L, SphereView view);

[[nodiscard]] std::string sphere_plot_script(const model::Case& c, const SpinAnalysis& s,
                                             const std::filesystem::path& png, const std::filesystem::path& svg);
void write_sphere_plot(const model::Case& c, const SpinAnalysis& s, const std::filesystem::path& png,
                       const std::filesystem::path& svg);

}  // namespace sailcone::plot
