// sailcone — the documents of `sailcone periodic` for a quasi-periodic response
// (api/quasi_periodic_response): the JSON document (schema sailcone.quasi_periodic, written to
// periodic.json), a CSV of the last window's samples, and the terminal summary. Each states
// its method: the invariant torus (the `torus` object) and the long simulation. Units: statistics in deg (keys say
// so), exponents per orbit and per second, samples' angles in rad.
#pragma once

#include <ostream>
#include <string>

#include "sailcone/api/quasi_periodic_response.hpp"
#include "sailcone/output/json_output.hpp"

namespace sailcone::output {

[[nodiscard]] ojson quasi_periodic_document(const config::SimulationSpec& spec, const QuasiPeriodicResponse& r,
                                            const QuasiPeriodicOptions& options);
/// One row per sample of the last window: t [orbits], t [s], beta, phi [rad], n_L, pointing error [deg].
void write_quasi_periodic_csv(std::ostream& out, const QuasiPeriodicResponse& r);
[[nodiscard]] std::string quasi_periodic_text(const QuasiPeriodicResponse& r);

}  // namespace sailcone::output
