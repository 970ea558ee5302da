// sailcone jobs — the design-review report (`sailcone report`): for a config holding a case
// and, optionally, a `simulation` and a `trade` section, it runs the analyses every other
// command runs — the derived coefficients (Eqs. 17-24), the equilibria against spin and the
// stable set per spin interval (Eqs. 28-31, 57-64, or the numerical engine), k_min along every
// branch and for the chosen target (Eq. 70, Sec. V.C), the simulation with its pointing error
// (Eq. 1 with Eqs. 65, 66, 70), and when the config has them the periodic responses (sun off
// the normal), the season (a placed orbit), the Monte Carlo study and the minimum damping gain,
// the trade study and its maps — writes their figures and one self-contained HTML page that
// opens with the verdict, with every number's unit and method.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace sailcone::jobs {

struct DesignReportOptions {
  std::size_t bifurcation_points = 801;  ///< spin grid of the diagram and of the k_min curves, 2 to 1e5
  unsigned threads = 0;                  ///< trade study worker threads; 0: every core
  /// The trade study goes on from the journal a killed report left (DIR/trade/points.jsonl.partial);
  /// every other section is recomputed (they take seconds).
  bool resume = false;
  /// Called with (sections done, sections) before each section and at the end; optional (the
  /// CLI's progress bar).
  std::function<void(std::size_t, std::size_t)> progress;
  void validate() const;  ///< throws std::invalid_argument naming the field
};

struct DesignReportResult {
  std::vector<std::string> files;  ///< written in the directory (report.html last), relative names
  std::size_t figures = 0;         ///< inlined in report.html
  bool simulation = false;         ///< the config had a simulation section
  bool trade = false;              ///< the config had a trade section
};

/// The report's fixed outputs (those a rerun would replace), for the refusal before any work.
[[nodiscard]] const std::vector<const char*>& design_report_outputs();

/// Reads `config_file` (validating every section first: a bad key is refused before anything is
/// written) and writes the figures and `dir`/report.html. `dir` must exist and be the caller's
/// (cli/output_set locks it); the trade study writes into `dir`/trade.
DesignReportResult write_design_report(const std::string& config_file, const std::filesystem::path& dir,
                                       const DesignReportOptions& options = {});

/// Validation only: parses every section of `config_file` as write_design_report would.
void check_design_report_config(const std::string& config_file);

}  // namespace sailcone::jobs
