// sailcone — a case: what every analysis is run on. The coefficients of Eqs. (17), (19),
// (24) (τ_am, τ_sm, I_n, I_T, ω_o), the physical design they were derived from when the
// case was given physically, and the sun direction (ŝ = ±ô; Sec. III assumes ŝ = ô).
// Readers build it (config/case_config); every analysis, writer and plot reads it.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "sailcone/model/coefficients.hpp"
#include "sailcone/model/design.hpp"
#include "sailcone/model/sun.hpp"

namespace sailcone::model {

/// Which form of the config the coefficients came from.
enum class CoefficientSource { physical, coefficients };
/// "physical" or "coefficients".
[[nodiscard]] std::string_view source_label(CoefficientSource s);

struct Case {
  std::string description;           ///< free text from the config, may be empty
  std::string origin;                ///< the file it came from, or "embedded default"
  std::optional<Design> design;      ///< the physical form, when given
  bool cm_offset_from_bus_position;  ///< r_c was derived from sailcraft.bus_position
  Coefficients coefficients;         ///< what every analysis uses
  CoefficientSource source;          ///< which form the coefficients came from
  SunDirection sun;                  ///< top-level `sun_direction`, default orbit_normal
};

/// When the case's orbit is outside the closed forms' question (an eccentric orbit, or one placed
/// among the seasons whose sun leaves the normal), what they answer instead: the circle of the
/// same semi-major axis with the sun on its normal. nullopt on the paper's geometry.
[[nodiscard]] std::optional<std::string> closed_form_scope_note(const Case& c);

}  // namespace sailcone::model

namespace sailcone {
using model::Case;
}  // namespace sailcone
