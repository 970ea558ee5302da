// sailcone — what every plot shares: the embedded style (plots/style.gp), the colour-blind-safe
// line palette (Okabe & Ito) and the perceptually uniform map palette (viridis), safe text for
// gnuplot's enhanced-text titles, and running gnuplot so that a PNG and an SVG are written whole
// or not at all. No equations of the paper here.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace sailcone::plot {

/// Okabe & Ito's eight colours, distinguishable under the common colour-vision deficiencies
/// (M. Okabe, K. Ito, "Color Universal Design", 2008). Every line plot draws from these.
namespace okabe_ito {
inline constexpr std::string_view black = "#000000";
inline constexpr std::string_view orange = "#E69F00";
inline constexpr std::string_view sky_blue = "#56B4E9";
inline constexpr std::string_view bluish_green = "#009E73";
inline constexpr std::string_view yellow = "#F0E442";
inline constexpr std::string_view blue = "#0072B2";
inline constexpr std::string_view vermillion = "#D55E00";
inline constexpr std::string_view reddish_purple = "#CC79A7";
}  // namespace okabe_ito

/// The shared style (borders, tics, grid, key, the line styles of the bifurcation diagram).
[[nodiscard]] std::string_view embedded_plot_style();

/// `set palette defined (...)` with viridis (matplotlib's perceptually uniform map), for
/// every colour map.
[[nodiscard]] std::string_view viridis_palette();

/// Runs gnuplot on a script that writes the two temporary paths it is given, then renames
/// both outputs into place (shared by every plot). Throws output::io_error on failure.
void run_gnuplot_two_outputs(
    const std::function<std::string(const std::filesystem::path&, const std::filesystem::path&)>& script,
    const std::filesystem::path& png, const std::filesystem::path& svg);

/// The axes of the azimuthal view of n in L (x = beta cos phi, y = beta sin phi, seen from the
/// orbit normal) with the key beside a square plot, at fixed margins so that plot and key stand
/// where they stand in both terminals: the periodic and quasi-periodic path plots.
[[nodiscard]] std::string_view azimuthal_view_with_side_key();

/// A figure: its file name without extension, and the script of run_gnuplot_two_outputs.
struct Figure {
  std::string name;  ///< "periodic_path": periodic_path.png and periodic_path.svg
  std::function<std::string(const std::filesystem::path&, const std::filesystem::path&)> script;
};

/// Each figure into dir/<name>.png and .svg, one gnuplot per figure, side by side (gnuplot is
/// a process of its own: the figures of a command take the time of the slowest). Every figure
/// is attempted; the first failure in figure order is rethrown.
void run_gnuplot_figures(const std::vector<Figure>& figures, const std::filesystem::path& dir);

/// The plot command `cmd` drawn once to a PNG and once to an SVG (sizes in pixels).
[[nodiscard]] std::string png_and_svg_passes(const std::string& cmd, const std::filesystem::path& png,
                                             const std::filesystem::path& svg, int png_width, int png_height,
                                             int svg_width, int svg_height);

/// A PNG that ends with its IEND chunk, or an SVG that ends with </svg>: what gnuplot writes
/// whole (a full disk or a killed gnuplot leaves a file cut short).
[[nodiscard]] bool plot_file_complete(const std::filesystem::path& file);

/// Text shown as written inside a double-quoted enhanced-text string: the markup characters
/// (_ ^ { } @ & ~) are escaped so that "k_n" stays "k_n", '"' becomes ', and control
/// characters and backslashes (which would end or change the command) become spaces.
[[nodiscard]] std::string enhanced_safe_text(std::string s);
/// Text safe inside a double-quoted noenhanced title: only what would end the command ('"',
/// control characters) is replaced.
[[nodiscard]] std::string noenhanced_safe_text(std::string s);

/// A title of at most `max_lines` lines of about `width` characters, broken between words and
/// joined with gnuplot's "\n"; what does not fit ends in "…" at a word boundary, never inside
/// a parenthesis left open. Made enhanced-safe.
[[nodiscard]] std::string wrapped_title(const std::string& text, std::size_t width = 95, std::size_t max_lines = 2);

/// A figure's title for enhanced text: `head` on its own line, then `description` (a config's,
/// free text) under it in smaller type over at most two lines of about `width` characters. The
/// head is never cut: only a description longer than two lines ends in "…".
[[nodiscard]] std::string titled(const std::string& head, const std::string& description, std::size_t width = 120);

/// ' quoted for gnuplot.
[[nodiscard]] std::string gnuplot_quote(const std::filesystem::path& p);

}  // namespace sailcone::plot
