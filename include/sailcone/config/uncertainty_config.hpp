// sailcone — the uncertainty box of the robust-gain search (`min-gain --uncertainty FILE`).
// A JSON object with any of the keys tau_am, tau_sm, inertia_normal, inertia_transverse,
// orbit_rate, spin; each either {"relative": r} (nominal * (1 +- r), 0 <= r < 1) or
// {"min": a, "max": b} in SI units (spin in rad/s; or {"min_ratio": a, "max_ratio": b} in
// omega_no/omega_o). Absent keys are exact. The box must contain the nominal value.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "sailcone/control/robust_gain.hpp"

namespace sailcone::config {

/// Throws std::invalid_argument with the key path ("uncertainty.tau_am.relative: ...").
[[nodiscard]] control::ParameterBox parse_uncertainty(const nlohmann::json& j,
                                                      const std::array<double, 6>& nominal);
[[nodiscard]] control::ParameterBox load_uncertainty_file(const std::string& path,
                                                          const std::array<double, 6>& nominal);

}  // namespace sailcone::config
