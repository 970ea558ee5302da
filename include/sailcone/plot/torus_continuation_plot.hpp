// sailcone — the diagram of `sailcone continue` on a quasi-periodic config
// (api/torus_continuation): the torus's mean pointing error against the key, stable solid and
// unstable dashed, its min-max band, the largest normal multiplier modulus on the right axis
// with the unit line, and every stability change marked and labelled. No equations of the
// paper here.
#pragma once

#include <filesystem>
#include <string>

#include "sailcone/api/torus_continuation.hpp"

namespace sailcone::plot {

/// The gnuplot script of the diagram (for the tests), drawn to png and svg.
[[nodiscard]] std::string torus_continuation_script(const TorusContinuationResult& r, const std::string& parameter,
                                                    const std::string& title, const std::filesystem::path& png,
                                                    const std::filesystem::path& svg);
/// DIR/continuation.{png,svg}.
void write_torus_continuation_plot(const TorusContinuationResult& r, const std::string& parameter,
                                   const std::string& title, const std::filesystem::path& dir);

}  // namespace sailcone::plot
