// sailcone — the bifurcation sweep as a table (bifurcation.csv): one row per equilibrium per
// spin, flat columns with their units in the header, for a spreadsheet or pandas. The same
// numbers as bifurcation.json's `spins` (Eqs. 28-31 for the equilibria, 57-64 for the two
// stability conditions of each type), the same ids as every other document: `id` unsigned
// ("III.A.1") with `cos_beta_sign`, and `signed_id` ("III.A.1-").
#pragma once

#include <ostream>

#include "sailcone/api/bifurcation_sweep.hpp"

namespace sailcone::output {

/// Columns: spin_ratio [-], omega_n [rad/s], id, signed_id, type, cos_beta_sign, beta [rad],
/// phi [rad], n_L_r, n_L_v, n_L_o [-], condition_1, margin_1 [N m], condition_2,
/// margin_2 [N m] (empty for a numerical root), verdict, method.
void write_bifurcation_csv(std::ostream& out, const BifurcationResult& r);

}  // namespace sailcone::output
