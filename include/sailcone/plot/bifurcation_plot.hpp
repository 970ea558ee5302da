// sailcone — the bifurcation diagram of Fig. 4 as PNG and SVG through gnuplot.
// x = omega_no/omega_o, y = cos beta (or beta); stable branches black, unstable gray,
// every branch labelled, type II marked at zero spin, births/deaths at |cos b| = 1
// (Eqs. 31a-f) and the type I stability changes (57), (58) marked. Styling:
// plots/style.gp, embedded at build time.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sailcone/api/bifurcation_curves.hpp"
#include "sailcone/api/bifurcation_sweep.hpp"
#include "sailcone/model/case.hpp"
#include "sailcone/numeric/verification.hpp"
#include "sailcone/plot/gnuplot.hpp"

namespace sailcone::plot {

enum class YAxis { cos_beta, beta };

struct PlotPoint {
  double x;  ///< omega_no/omega_o
  double y;  ///< cos beta or beta [rad]
};

struct BifurcationPlotOptions {
  YAxis y_axis = YAxis::cos_beta;
  std::size_t max_samples = 4001;        ///< grid points drawn at most (exact ends are always added)
  std::vector<PlotPoint> disagreements;  ///< marked in red (bifurcation --verify); filled from the
                                         ///< result's comparisons by write_bifurcation_plot
};

/// Where the closed form and the numerical engine disagree (or a root is missing on either
/// side), in plot coordinates.
[[nodiscard]] std::vector<PlotPoint> disagreement_points(const model::Case& c,
                                                         const std::vector<numeric::SpinComparison>& cmp, YAxis axis);

/// The complete gnuplot script (styling, data blocks, labels, two plot passes) that
/// writes `png` and `svg`, drawing the curves of a closed-form sweep (bifurcation_curves).
/// A pure function, so that the figure's content is testable.
[[nodiscard]] std::string bifurcation_plot_script(const model::Case& c, const BifurcationCurves& curves,
                                                  const BifurcationPlotOptions& options,
                                                  const std::filesystem::path& png, const std::filesystem::path& svg);

/// The diagram from the numerical engine alone (where the closed forms do not apply): every
/// equilibrium found at each grid spin as a point, black when stable (damped eigenvalues).
[[nodiscard]] std::string numerical_bifurcation_plot_script(
    const model::Case& c, const std::vector<double>& grid,
    const std::vector<std::vector<numeric::NumericalEquilibrium>>& per_spin, YAxis axis,
    const std::filesystem::path& png, const std::filesystem::path& svg);
void write_numerical_bifurcation_plot(const model::Case& c, const std::vector<double>& grid,
                                      const std::vector<std::vector<numeric::NumericalEquilibrium>>& per_spin,
                                      YAxis axis, const std::filesystem::path& png, const std::filesystem::path& svg);

/// Runs gnuplot on that script, writing both files atomically. Throws output::io_error when
/// gnuplot cannot be run or does not produce the files.
void write_bifurcation_plot(const model::Case& c, const BifurcationCurves& curves,
                            const BifurcationPlotOptions& options, const std::filesystem::path& png,
                            const std::filesystem::path& svg);

/// The diagram of a sweep as analysed: closed-form branches (with the disagreements of a
/// verified sweep marked), or the numerical engine's roots where the closed forms do not apply.
void write_bifurcation_plot(const model::Case& c, const BifurcationResult& result,
                            const BifurcationPlotOptions& options, const std::filesystem::path& png,
                            const std::filesystem::path& svg);

}  // namespace sailcone::plot
