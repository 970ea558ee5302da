// sailcone — versioned JSON documents (README "Output schema"). Pure translation of the
// analysis structs; every number in SI units and radians as named in each document's
// "units" object. Documents: sailcone.params, sailcone.equilibria, sailcone.bifurcation.
#pragma once

#include <ostream>
#include <vector>

#include <nlohmann/json.hpp>

#include "sailcone/equilibria/bifurcation.hpp"
#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/io/config.hpp"

namespace sailcone::io {

using ojson = nlohmann::ordered_json;

inline constexpr int schema_version = 1;

/// The case: origin, the validated inputs, which form the coefficients came from.
[[nodiscard]] ojson case_json(const Case& c);
/// Every derived quantity with its unit.
[[nodiscard]] ojson derived_json(const Case& c);
[[nodiscard]] ojson equilibrium_json(const equilibria::Equilibrium& e, double orbit_rate);
[[nodiscard]] ojson branches_json(const model::Coefficients& k);
[[nodiscard]] ojson type_i_thresholds_json(const model::Coefficients& k);

/// `sailcone params --json`.
[[nodiscard]] ojson params_document(const Case& c);
/// `sailcone equilibria --json`: every equilibrium at one spin ratio omega_no/omega_o.
[[nodiscard]] ojson equilibria_document(const Case& c, double spin_ratio);
/// `sailcone bifurcation`: streamed, one spin per line, so that large grids need no
/// document in memory.
void write_bifurcation_document(std::ostream& out, const Case& c, const std::vector<double>& grid,
                                double spin_ratio_min, double spin_ratio_max,
                                std::size_t points_requested);

}  // namespace sailcone::io
