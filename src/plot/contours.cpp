#include "sailcone/plot/contours.hpp"
#include "sailcone/exceptions.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace sailcone::plot {

std::vector<ContourSegment> contour_segments(const std::vector<double>& x, const std::vector<double>& y,
                                             const std::vector<std::vector<double>>& z, double level) {
  if (z.size() != x.size()) throw input_error(fmt::format("z: {} columns for {} x values", z.size(), x.size()));
  for (const auto& col : z) {
    if (col.size() != y.size()) throw input_error(fmt::format("z: {} rows for {} y values", col.size(), y.size()));
  }
  std::vector<ContourSegment> out;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    for (std::size_t j = 0; j + 1 < y.size(); ++j) {
      // Corners counter-clockwise from (x_i, y_j).
      const double cx[4] = {x[i], x[i + 1], x[i + 1], x[i]};
      const double cy[4] = {y[j], y[j], y[j + 1], y[j + 1]};
      const double v[4] = {z[i][j], z[i + 1][j], z[i + 1][j + 1], z[i][j + 1]};
      if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) && std::isfinite(v[3]))) continue;
      int mask = 0;
      for (int k = 0; k < 4; ++k) mask |= (v[k] >= level ? 1 : 0) << k;
      if (mask == 0 || mask == 15) continue;
      // Where the level crosses edge k (from corner k to corner k+1).
      const auto cross = [&](int k) {
        const int a = k, b = (k + 1) % 4;
        const double t = (level - v[a]) / (v[b] - v[a]);
        return std::pair{cx[a] + t * (cx[b] - cx[a]), cy[a] + t * (cy[b] - cy[a])};
      };
      std::vector<int> edges;
      for (int k = 0; k < 4; ++k) {
        const bool a = (mask >> k) & 1, b = (mask >> ((k + 1) % 4)) & 1;
        if (a != b) edges.push_back(k);
      }
      const auto add = [&](int e0, int e1) {
        const auto [x0, y0] = cross(e0);
        const auto [x1, y1] = cross(e1);
        out.push_back({x0, y0, x1, y1});
      };
      if (edges.size() == 2) {
        add(edges[0], edges[1]);
      } else {
        // A saddle (opposite corners alike): the cell's mean decides which pairs join.
        const bool centre_high = 0.25 * (v[0] + v[1] + v[2] + v[3]) >= level;
        const bool corner0_high = mask & 1;
        if (centre_high == corner0_high) {
          add(0, 1), add(2, 3);
        } else {
          add(3, 0), add(1, 2);
        }
      }
    }
  }
  return out;
}

std::vector<double> linear_levels(double lo, double hi, std::size_t count) {
  std::vector<double> out;
  if (!(hi > lo) || count == 0) return out;
  const double raw = (hi - lo) / static_cast<double>(count);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * p;
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  }
  // Multiples of the step, so that zero is one of them when it lies inside.
  for (double k = std::ceil(lo / step); k * step <= hi; k += 1.0) {
    const double v = k * step;
    out.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  }
  return out;
}

std::vector<double> decade_levels(double lo, double hi, std::size_t max_count) {
  std::vector<double> out;
  if (!(lo > 0.0) || !(hi > lo)) return out;
  const int d0 = static_cast<int>(std::floor(std::log10(lo)));
  const int d1 = static_cast<int>(std::ceil(std::log10(hi)));
  for (const bool fine : {true, false}) {
    out.clear();
    for (int d = d0; d <= d1; ++d) {
      for (const double m : fine ? std::vector<double>{1.0, 2.0, 5.0} : std::vector<double>{1.0}) {
        const double v = m * std::pow(10.0, d);
        if (v >= lo && v <= hi) out.push_back(v);
      }
    }
    if (out.size() <= max_count) break;
  }
  return out;
}

}  // namespace sailcone::plot
