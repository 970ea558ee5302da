#include "sailcone/sim/sample_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace sailcone::sim {

std::optional<SampleStatistics> sample_statistics(std::vector<double> v) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const auto n = static_cast<double>(v.size());
  // Summed as x/n in sorted order: the published documents' digits depend on this order.
  double mean = 0.0;
  for (double x : v) mean += x / n;
  double var = 0.0;
  for (double x : v) var += (x - mean) * (x - mean) / n;
  auto q = [&](double f) { return v[static_cast<std::size_t>(std::round(f * static_cast<double>(v.size() - 1)))]; };
  return SampleStatistics{mean, std::sqrt(var), v.front(), q(0.05), q(0.5), q(0.95), v.back(), v.size()};
}

}  // namespace sailcone::sim
