// sailcone — the uncertainty box of the robust-gain search (`min-gain --uncertainty FILE`, and
// the same file for `trade` and `season`). A JSON object in two vocabularies, mixed freely:
//  * coefficient keys: tau_am, tau_sm, inertia_normal, inertia_transverse, orbit_rate, spin;
//  * physical keys, mirroring the case config: "sailcraft": {cm_offset, specular_fraction,
//    drag_coefficient, sail_mass, bus_mass, sail_area, inertia_normal, inertia_transverse} and
//    "environment": {density} or {solar_activity} (the nrlmsise00 atmosphere only).
// Each key is {"relative": r} (nominal * (1 +- r), 0 <= r < 1) or {"min": a, "max": b} in SI
// units (spin in rad/s, or {"min_ratio", "max_ratio"} in omega_no/omega_o); solar activity is
// {"min", "max"} as levels ("minimum", "mean", "maximum") or as F10.7 [sfu]. Absent keys are
// exact; every box must contain its nominal value.
// A physical point maps to the six parameters through the one design model
// (model::coefficients_from_design): its coefficients are those of a real body. With physical
// keys present a coefficient key (other than spin) becomes a factor on the mapped value
// (x / nominal), a model-form uncertainty on top. Solar activity moves F10.7 and F10.7A together
// (Ap piecewise linearly between the ends through the nominal), and the density is the
// NRLMSISE-00 orbit average at each activity, tabulated over the range (65 nodes, linear in
// ln rho; the nominal point exact). A box reaching I_n > 2 I_T (no rigid body) is intersected
// with the physical region, and says so (UncertaintyBox::region_note).
#pragma once

#include <array>
#include <functional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "sailcone/control/robust_gain.hpp"
#include "sailcone/model/case.hpp"

namespace sailcone::config {

/// The coefficient form alone (coefficient keys only), around `nominal` (SI, the order of
/// control::uncertain_parameter_names). Throws std::invalid_argument with the key path
/// ("uncertainty.tau_am.relative: ...").
[[nodiscard]] control::ParameterBox parse_uncertainty(const nlohmann::json& j, const std::array<double, 6>& nominal);
[[nodiscard]] control::ParameterBox load_uncertainty_file(const std::string& path,
                                                          const std::array<double, 6>& nominal);

/// Whether an absolute box must contain the case's own value. `skipped` checks everything else
/// (keys, ranges, physical bodies): for a box read once and used around many cases (each season
/// date, each trade point), each of which checks its own nominal where the box is used.
enum class NominalCheck { required, skipped };

/// Any mix, around case `c` with the commanded spin `spin` [rad/s]. Physical keys need the
/// case's physical form; a box that holds a non-physical body (a mass <= 0, f_s outside
/// [0, 1], C_D outside [0, 10], an activity outside the model's range) is refused.
[[nodiscard]] control::UncertaintyBox parse_uncertainty_box(const nlohmann::json& j, const Case& c, double spin,
                                                            NominalCheck nominal = NominalCheck::required);
[[nodiscard]] control::UncertaintyBox load_uncertainty_box(const std::string& path, const Case& c, double spin);

/// The box of `j` around any case and spin [rad/s] (parse_uncertainty_box with the nominal
/// required): what a season reads around each date's case. The JSON is copied.
[[nodiscard]] std::function<control::UncertaintyBox(const Case&, double)> uncertainty_box_at(const nlohmann::json& j);

}  // namespace sailcone::config
