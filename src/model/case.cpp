#include "sailcone/model/case.hpp"

#include <fmt/format.h>

namespace sailcone::model {

std::string_view source_label(CoefficientSource s) {
  return s == model::CoefficientSource::physical ? "physical" : "coefficients";
}

std::optional<std::string> closed_form_scope_note(const Case& c) {
  if (!c.design) return std::nullopt;
  const astro::Orbit& o = c.design->orbit;
  std::string what;
  if (o.eccentricity != 0.0) what = fmt::format("eccentric (e = {})", o.eccentricity);
  if (o.placement) {
    if (!what.empty()) what += " and ";
    what += fmt::format("placed among the seasons (epoch {}), so its sun leaves the normal", o.placement->epoch);
  }
  if (what.empty()) return std::nullopt;
  return fmt::format(
      "this case's orbit is {}; the closed forms and the equilibrium engine answer the circle of the same "
      "semi-major axis with the sun on its normal (the paper's Sec. III); simulate, periodic and season take "
      "the orbit as it is",
      what);
}

}  // namespace sailcone::model
