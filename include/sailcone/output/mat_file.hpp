// sailcone — linear.mat, the linear models of `sailcone linearize` (api/linear_analysis) as a
// MATLAB MAT-file (level 5, written with libmatio), so that `load linear.mat; sys =
// ss(A, B, C, D)` works in MATLAB and in GNU Octave with its control package.
// Top level: the primary model (the control target's equilibrium, else the --target one, else
// the first): A, B, C, D, A_open, K (commanded torque = -K x), state_names, state_units,
// input_names, output_names (cell arrays of char), id, and omega_o [rad/s]. `models`: a 1 x N
// struct array of every equilibrium's model with the same fields and `stable`.
// `responses`: a 1 x M struct array of the periodic responses (forced case): monodromy,
// multipliers (complex column), period [s], stable. Written under a temporary name and renamed.
#pragma once

#include <filesystem>

#include "sailcone/api/linear_analysis.hpp"

namespace sailcone::output {

/// Throws output::io_error when the file cannot be written whole.
void write_linear_mat(const std::filesystem::path& target, const LinearAnalysis& a);

}  // namespace sailcone::output
