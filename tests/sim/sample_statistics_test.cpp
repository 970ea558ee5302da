// Statistics of a Monte Carlo sample against values worked by hand.
#include "sailcone/sim/sample_statistics.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace sailcone::sim {
namespace {

TEST(SampleStatistics, HandWorkedSample) {
  // {1, ..., 21} shuffled: mean 11, population variance (21^2 - 1) / 12 = 36.67, nearest-rank
  // quantiles at sorted indices round(0.05 * 20) = 1, 10 and 19.
  std::vector<double> v;
  for (int i = 21; i >= 1; i -= 2) v.push_back(i);
  for (int i = 2; i <= 20; i += 2) v.push_back(i);
  const auto s = sample_statistics(v);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->count, 21u);
  EXPECT_NEAR(s->mean, 11.0, 1e-13);
  EXPECT_NEAR(s->sd, std::sqrt(440.0 / 12.0), 1e-13);
  EXPECT_EQ(s->min, 1.0);
  EXPECT_EQ(s->p05, 2.0);
  EXPECT_EQ(s->p50, 11.0);
  EXPECT_EQ(s->p95, 20.0);
  EXPECT_EQ(s->max, 21.0);
}

TEST(SampleStatistics, OneValueAndNone) {
  const auto one = sample_statistics({0.25});
  ASSERT_TRUE(one.has_value());
  EXPECT_EQ(one->mean, 0.25);
  EXPECT_EQ(one->sd, 0.0);
  EXPECT_EQ(one->p05, 0.25);
  EXPECT_EQ(one->p95, 0.25);
  EXPECT_FALSE(sample_statistics({}).has_value());
}

}  // namespace
}  // namespace sailcone::sim
