// sailcone — a trade study's points as one flat table (points.csv): one row per design point,
// the inputs, the coefficients of Eqs. (17)-(24), the equilibrium counts and map class, the
// best stable orbit raiser, the target's k_min (Sec. V.C) and raising rate, and the optimum.
// Built from the study's record file (points.jsonl), so that resumed and MPI-run studies give
// the same bytes as a single run. No equations of its own.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace sailcone::output {

/// The header: every column's name with its unit as a suffix (`_m`, `_kg`, `_N_m`, `_rad`,
/// `_km_per_day`, ...; none for dimensionless columns and text).
/// With `with_robust` (trade.uncertainty) 5 more at the end: robust_found, robust_confirmed,
/// robust_k_min_N_m_per_rad, robust_worst_pointing_error_deg, robust_error.
/// With `with_season` (a study off the paper's geometry) 17 more: the orbit's eccentricity, plane
/// and epoch, and the worst date's figures (trade/season_point).
[[nodiscard]] std::string points_csv_header(bool with_season = false, bool with_robust = false);

/// One row from one point record of points.jsonl (a record with an `error` has only its index
/// and the error filled). Empty cells where a value does not apply (no target, no optimum).
[[nodiscard]] std::string points_csv_row(const nlohmann::json& record, bool with_season = false,
                                         bool with_robust = false);

/// The same row read straight from the record's text, in one pass without building the JSON
/// tree (the tree cost more than the point's analysis): the same bytes as points_csv_row of
/// the parsed line (a number's cell is the record's own shortest round-trip text, a string's
/// its unescaped value). For a line the pass does not take (a column naming an object or
/// array, or a line that is not one JSON object) it falls back to the parse, so what it
/// refuses is what the parse refuses.
[[nodiscard]] std::string points_csv_row_of_line(std::string_view line, bool with_season = false,
                                                 bool with_robust = false);

/// Every record of `records` (points.jsonl; its header line skipped) as points.csv on `csv`.
/// Throws output::io_error when the file cannot be read, std::runtime_error naming the line
/// when a record does not parse.
void write_points_csv(const std::filesystem::path& records, std::ostream& csv, bool with_season = false,
                      bool with_robust = false);

}  // namespace sailcone::output
