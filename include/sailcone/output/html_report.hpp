// sailcone — a self-contained HTML page for a design review: sections of text, tables and
// figures, the figures inlined as SVG (no file, font or script is fetched from anywhere), and a
// small inline check that marks on the page how many figures the browser actually drew (what
// the browser test reads). No equations of its own.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sailcone::output {

class HtmlReport {
 public:
  explicit HtmlReport(std::string title);
  void section(std::string_view heading);
  /// The review's answer in one line, shown under the title whatever is added after it.
  void verdict(std::string_view text);
  /// A list of links (text, href), both escaped.
  void links(const std::vector<std::pair<std::string, std::string>>& items);
  /// Plain text, escaped.
  void paragraph(std::string_view text);
  /// A table of plain-text cells (escaped); `header` names the columns, with their units.
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
  /// An SVG document (gnuplot's, with or without its XML prolog) drawn in the page, with a
  /// caption; its text is raised to at least min_text_px as the page draws it (with_legible_text).
  /// Throws std::invalid_argument when the text holds no <svg element.
  void figure(std::string_view svg, std::string_view caption);
  /// The whole page.
  [[nodiscard]] std::string html() const;
  [[nodiscard]] std::size_t figures() const { return figures_; }

 private:
  std::string title_;
  std::string verdict_;
  std::string body_;
  std::size_t figures_ = 0;
};

/// `svg` with every id it defines or refers to (id="x", url(#x), href="#x") prefixed, so that
/// several SVG documents can share one HTML page without their ids colliding.
[[nodiscard]] std::string prefixed_ids(std::string_view svg, std::string_view prefix);

/// [px] the width the page draws a figure at (its column: 1250 px less the padding), and the
/// smallest text size it may show.
inline constexpr double page_width_px = 1218.0;
inline constexpr double min_text_px = 11.0;

/// `svg` with every font-size="S" that the page, drawing the SVG's viewBox width at
/// `page_width_px`, would show under `min_px` raised to show at `min_px`.
[[nodiscard]] std::string with_legible_text(std::string_view svg, double page_width_px, double min_px);

/// `text` with &, <, >, " escaped for HTML.
[[nodiscard]] std::string html_escape(std::string_view text);

}  // namespace sailcone::output
