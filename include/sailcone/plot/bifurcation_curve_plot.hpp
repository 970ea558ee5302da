// sailcone — the figure of a two-parameter continuation (api/bifurcation_curve): the curve in
// (parameter, parameter2), solid where the first Lyapunov coefficient says supercritical and
// dashed where subcritical, its codimension-two points marked and labelled (GH, BT, ZH, HH).
#pragma once

#include <filesystem>
#include <string>

#include "sailcone/api/bifurcation_curve.hpp"

namespace sailcone::plot {

/// DIR/bifurcation_curve.{png,svg}.
void write_bifurcation_curve_plot(const BifurcationCurveResult& r, const std::string& title,
                                  const std::filesystem::path& dir);

}  // namespace sailcone::plot
