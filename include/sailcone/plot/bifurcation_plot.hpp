// sailcone — the bifurcation diagram of Fig. 4 as PNG and SVG through gnuplot.
// x = omega_no/omega_o, y = cos beta (or beta); stable branches black, unstable gray,
// every branch labelled, type II marked at zero spin, births/deaths at |cos b| = 1
// (Eqs. 31a-f) and the type I stability changes (57), (58) marked. Styling:
// plots/bifurcation.gp, embedded at build time.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sailcone/api/bifurcation_curves.hpp"
#include "sailcone/api/bifurcation_sweep.hpp"
#include "sailcone/model/case.hpp"
#include "sailcone/numeric/verification.hpp"

namespace sailcone::plot {

enum class YAxis { cos_beta, beta };

struct PlotPoint {
  double x;  ///< omega_no/omega_o
  double y;  ///< cos beta or beta [rad]
};

struct BifurcationPlotOptions {
  YAxis y_axis = YAxis::cos_beta;
  std::size_t max_samples = 4001;  ///< grid points drawn at most (exact ends are always added)
  std::vector<PlotPoint> disagreements;  ///< marked in red (bifurcation --verify); filled from the
                                         ///< result's comparisons by write_bifurcation_plot
};

/// Where the closed form and the numerical engine disagree (or a root is missing on either
/// side), in plot coordinates.
[[nodiscard]] std::vector<PlotPoint> disagreement_points(const model::Case& c,
                                                         const std::vector<numeric::SpinComparison>& cmp,
                                                         YAxis axis);

/// The complete gnuplot script (styling, data blocks, labels, two plot passes) that
/// writes `png` and `svg`, drawing the curves of a closed-form sweep (bifurcation_curves).
/// A pure function, so that the figure's content is testable.
[[nodiscard]] std::string bifurcation_plot_script(const model::Case& c, const BifurcationCurves& curves,
                                                  const BifurcationPlotOptions& options,
                                                  const std::filesystem::path& png,
                                                  const std::filesystem::path& svg);

/// The diagram from the numerical engine alone (where the closed forms do not apply): every
/// equilibrium found at each grid spin as a point, black when stable (damped eigenvalues).
[[nodiscard]] std::string numerical_bifurcation_plot_script(
    const model::Case& c, const std::vector<double>& grid,
    const std::vector<std::vector<numeric::NumericalEquilibrium>>& per_spin, YAxis axis,
    const std::filesystem::path& png, const std::filesystem::path& svg);
void write_numerical_bifurcation_plot(const model::Case& c, const std::vector<double>& grid,
                                      const std::vector<std::vector<numeric::NumericalEquilibrium>>& per_spin,
                                      YAxis axis, const std::filesystem::path& png,
                                      const std::filesystem::path& svg);

/// Runs gnuplot on that script, writing both files atomically. Throws output::io_error when
/// gnuplot cannot be run or does not produce the files.
void write_bifurcation_plot(const model::Case& c, const BifurcationCurves& curves,
                            const BifurcationPlotOptions& options,
                            const std::filesystem::path& png, const std::filesystem::path& svg);

/// The diagram of a sweep as analysed: closed-form branches (with the disagreements of a
/// verified sweep marked), or the numerical engine's roots where the closed forms do not apply.
void write_bifurcation_plot(const model::Case& c, const BifurcationResult& result, const BifurcationPlotOptions& options,
                            const std::filesystem::path& png, const std::filesystem::path& svg);

[[nodiscard]] std::string_view embedded_plot_style();

/// Runs gnuplot on a script that writes the two temporary paths it is given, then renames
/// both outputs into place (shared by every plot). Throws output::io_error on failure.
void run_gnuplot_two_outputs(const std::function<std::string(const std::filesystem::path&,
                                                             const std::filesystem::path&)>& script,
                             const std::filesystem::path& png, const std::filesystem::path& svg);

/// The plot command `cmd` drawn once to a PNG and once to an SVG (sizes in pixels).
[[nodiscard]] std::string png_and_svg_passes(const std::string& cmd, const std::filesystem::path& png,
                                             const std::filesystem::path& svg, int png_width, int png_height,
                                             int svg_width, int svg_height);

/// A PNG that ends with its IEND chunk, or an SVG that ends with </svg>: what gnuplot writes
/// whole (a full disk or a killed gnuplot leaves a file cut short).
[[nodiscard]] bool plot_file_complete(const std::filesystem::path& file);

/// Text safe inside a double-quoted enhanced-text title: '_' (a subscript) becomes a space,
/// '"' becomes ', and control characters (which would end the command) become spaces.
[[nodiscard]] std::string enhanced_safe_text(std::string s);
/// Text safe inside a double-quoted noenhanced title: only what would end the command ('"',
/// control characters) is replaced.
[[nodiscard]] std::string noenhanced_safe_text(std::string s);

/// ' quoted for gnuplot.
[[nodiscard]] std::string gnuplot_quote(const std::filesystem::path& p);

}  // namespace sailcone::plot
