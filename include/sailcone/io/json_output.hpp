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
#include "sailcone/numeric/verification.hpp"

namespace sailcone::io {

using ojson = nlohmann::ordered_json;

inline constexpr int schema_version = 1;

/// `schema`, `schema_version` and `generator` of every document.
[[nodiscard]] ojson document_header(std::string_view schema);

/// The case: origin, the validated inputs, which form the coefficients came from.
[[nodiscard]] ojson case_json(const Case& c);
/// Every derived quantity with its unit.
[[nodiscard]] ojson derived_json(const Case& c);
[[nodiscard]] ojson equilibrium_json(const equilibria::Equilibrium& e, double orbit_rate);
[[nodiscard]] ojson branches_json(const model::Coefficients& k);
[[nodiscard]] ojson type_i_thresholds_json(const model::Coefficients& k);

/// The numerical engine's view of one equilibrium (Hessian and eigenvalue verdicts).
[[nodiscard]] ojson numerical_json(const numeric::NumericalEquilibrium& e, double damping_gain);
/// A numerical equilibrium as a stand-alone entry (where no closed form matches or applies).
[[nodiscard]] ojson numerical_equilibrium_json(const numeric::NumericalEquilibrium& e,
                                               double omega_n, double orbit_rate, double damping_gain);
/// One spin's equilibria: closed form with the numerical verdicts attached when
/// `comparison` is given; numerical only when the closed form does not apply.
[[nodiscard]] ojson spin_json(const Case& c, double spin_ratio,
                              const numeric::SpinComparison* comparison, double damping_gain);
[[nodiscard]] ojson totals_json(const numeric::VerificationTotals& t);
/// One disagreeing spin, with a coefficients config that reproduces it
/// (`sailcone equilibria --config F --spin R --verify`).
[[nodiscard]] ojson verification_failure_json(const model::Coefficients& k, double omega_n,
                                              const numeric::SpinComparison& cmp);
/// `sailcone verify --json`.
[[nodiscard]] ojson verification_document(const Case& c, const numeric::VerificationTotals& t,
                                          const ojson& failures, bool random, double damping_gain);

/// `sailcone params --json`.
[[nodiscard]] ojson params_document(const Case& c);
/// `sailcone equilibria --json`: every equilibrium at one spin ratio omega_no/omega_o.
/// With `verify` the numerical engine's verdicts (damping gain k_d [N m s/rad]) are added;
/// where the closed forms do not apply the numerical engine gives the result.
[[nodiscard]] ojson equilibria_document(const Case& c, double spin_ratio, bool verify = false,
                                        double damping_gain = numeric::default_damping_gain);
/// `sailcone bifurcation`: streamed, one spin per line, so that large grids need no
/// document in memory.
/// `verification`, when given, holds one comparison per grid point (bifurcation --verify).
void write_bifurcation_document(std::ostream& out, const Case& c, const std::vector<double>& grid,
                                double spin_ratio_min, double spin_ratio_max,
                                std::size_t points_requested,
                                const std::vector<numeric::SpinComparison>* verification = nullptr,
                                double damping_gain = numeric::default_damping_gain);

}  // namespace sailcone::io
