// sailcone façade — where a case comes from: the paper's example (Sec. VI: 3 kg, 40 m²,
// 700 km; calibrated as in docs/explanation/model.md) or a JSON config in either form (physical, or
// coefficients τ_am, τ_sm, I_n, I_T, ω_o of Eqs. 17, 19, 24).
#pragma once

#include <filesystem>

#include "sailcone/model/case.hpp"

namespace sailcone {

/// The embedded paper example (analysis/paper-example.json).
[[nodiscard]] Case paper_example();
/// A case from a config file in either form; throws std::invalid_argument naming the key
/// path, the allowed range and the value received.
[[nodiscard]] Case load_case(const std::filesystem::path& path);

}  // namespace sailcone
