// sailcone — versioned JSON documents (docs/reference/outputs.md). Pure translation of the
// analysis structs; every number in SI units and radians as named in each document's
// "units" object. Documents: sailcone.params, sailcone.equilibria, sailcone.bifurcation.
#pragma once

#include <complex>
#include <ostream>
#include <vector>

#include <nlohmann/json.hpp>

#include "sailcone/api/bifurcation_sweep.hpp"
#include "sailcone/api/spin_analysis.hpp"
#include "sailcone/api/verification_run.hpp"
#include "sailcone/model/case.hpp"

namespace sailcone::output {

using ojson = nlohmann::ordered_json;

inline constexpr int schema_version = 1;

/// `schema`, `schema_version` and `generator` of every document.
[[nodiscard]] ojson document_header(std::string_view schema);
/// [[re, im], ...]: multipliers and eigenvalues as the documents write them.
[[nodiscard]] ojson complex_list_json(const std::vector<std::complex<double>>& values);

/// Throws std::runtime_error (an analysis failure: exit status 1) naming the key path of the
/// first NaN or infinity in `doc`: JSON would write it as null, where a number belongs.
/// Deliberate nulls (a settle time never reached, say) are JSON nulls and pass. A string
/// that is not UTF-8 (see utf8_text) fails the same way, before anything is written.
void check_finite(const ojson& doc, std::string_view what);

/// The document as written everywhere (indent 2, newline), after check_finite.
[[nodiscard]] std::string document_text(const ojson& doc, std::string_view what);

/// The case: origin, the validated inputs, which form the coefficients came from.
[[nodiscard]] ojson case_json(const Case& c);
/// Every derived quantity with its unit.
[[nodiscard]] ojson derived_json(const Case& c);
/// A closed-form equilibrium (method closed_form) as in every document's `equilibria`.
[[nodiscard]] ojson equilibrium_json(const Equilibrium& e, double orbit_rate);
[[nodiscard]] ojson equilibrium_json(const equilibria::Equilibrium& e, double orbit_rate);
[[nodiscard]] ojson branches_json(const model::Coefficients& k, const std::vector<equilibria::Branch>& branches);
[[nodiscard]] ojson type_i_thresholds_json(const model::Coefficients& k, const equilibria::TypeIThresholds& th);

/// The numerical engine's view of one equilibrium (Hessian and eigenvalue verdicts).
[[nodiscard]] ojson numerical_json(const numeric::NumericalEquilibrium& e, double damping_gain);
/// A numerical equilibrium as a stand-alone entry (where no closed form matches or applies).
[[nodiscard]] ojson numerical_equilibrium_json(const numeric::NumericalEquilibrium& e, double omega_n,
                                               double orbit_rate, double damping_gain);
/// One spin's equilibria as analysed (closed form, with the numerical checks when verified,
/// or numerical).
[[nodiscard]] ojson spin_json(const Case& c, const SpinAnalysis& a);
[[nodiscard]] ojson totals_json(const numeric::VerificationTotals& t);
/// One disagreeing spin, with a coefficients config that reproduces it
/// (`sailcone equilibria --config F --spin R --verify`).
[[nodiscard]] ojson verification_failure_json(const VerificationFailure& f);
/// `sailcone verify --json`.
[[nodiscard]] ojson verification_document(const Case& c, const VerificationResult& r);

/// `sailcone params --json`.
[[nodiscard]] ojson params_document(const Case& c);
/// `sailcone equilibria --json`: every equilibrium at one spin as analysed.
[[nodiscard]] ojson equilibria_document(const Case& c, const SpinAnalysis& a);
/// `sailcone bifurcation`: streamed, one spin per line, so that large grids need no
/// document in memory.
void write_bifurcation_document(std::ostream& out, const Case& c, const BifurcationResult& r);

/// [bytes] about what write_bifurcation_document writes (from a sample of its spins, +10 %),
/// so that a run can refuse before it writes when the disk cannot hold it.
[[nodiscard]] std::uintmax_t estimate_bifurcation_document_bytes(const Case& c, const BifurcationResult& r);

}  // namespace sailcone::output
