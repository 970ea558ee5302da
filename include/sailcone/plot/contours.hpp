// sailcone — contour lines of a field sampled on a rectilinear grid (marching squares), and
// the levels a reader expects on a map: round linear steps through zero, or 1-2-5 steps per
// decade on a log scale. Computed here, not by gnuplot, so that no line is drawn through a
// cell with a missing value and the lines are testable. No equations of the paper here.
#pragma once

#include <cstddef>
#include <vector>

namespace sailcone::plot {

struct ContourSegment {
  double x0, y0, x1, y1;  ///< in the grid's coordinates
};

/// The segments of the level line z = `level`. z[i][j] is the value at (x[i], y[j]); x and y
/// ascend. A cell with a non-finite corner yields no segment; saddles are resolved by the
/// cell's mean. Throws std::invalid_argument when the sizes disagree.
[[nodiscard]] std::vector<ContourSegment> contour_segments(const std::vector<double>& x, const std::vector<double>& y,
                                                           const std::vector<std::vector<double>>& z, double level);

/// Round levels (1, 2 or 5 times a power of ten apart) between lo and hi, about `count` of
/// them; zero is one of them whenever lo < 0 < hi.
[[nodiscard]] std::vector<double> linear_levels(double lo, double hi, std::size_t count = 8);

/// 1, 2 and 5 times each power of ten within [lo, hi] (lo > 0); only the powers of ten when
/// that would give more than `max_count`.
[[nodiscard]] std::vector<double> decade_levels(double lo, double hi, std::size_t max_count = 10);

}  // namespace sailcone::plot
