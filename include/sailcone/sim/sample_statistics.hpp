// sailcone — the statistics of a sample of one metric over Monte Carlo runs (Sec. V.D): mean,
// population standard deviation, extremes and the 5/50/95 % nearest-rank quantiles.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace sailcone::sim {

struct SampleStatistics {
  double mean;  ///< in the metric's unit
  double sd;    ///< population standard deviation (divides by the count)
  double min;
  double p05;  ///< nearest rank: the sorted value at round(0.05 (count - 1))
  double p50;
  double p95;
  double max;
  std::size_t count;  ///< values in the sample
};

/// nullopt for an empty sample (e.g. a settle orbit no run reached).
[[nodiscard]] std::optional<SampleStatistics> sample_statistics(std::vector<double> values);

}  // namespace sailcone::sim
