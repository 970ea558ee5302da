// The worst of a season (season::season_worst): each worst is the record where it happens,
// found only among the dates with a response (the sun angle among every date, ties to the
// longer eclipse), and nothing where no date has one.
#include "sailcone/season/season_sweep.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace sailcone::season {
namespace {

SeasonRecord record(const char* date, double sun_angle, double eclipse, bool found, double mean, double rate,
                    double mu) {
  SeasonRecord r{};
  r.date = date;
  r.sun_angle_to_orbit_normal = sun_angle;
  r.eclipse_fraction = eclipse;
  r.found = found;
  r.stable = found && mu < 1.0;
  r.pointing_error_mean = mean;
  r.pointing_error_peak_to_peak = 2.0 * mean;
  r.raise_rate_km_per_day = rate;
  r.orbit.max_multiplier_modulus = mu;
  return r;
}

TEST(SeasonWorst, EachWorstIsTheRecordWhereItHappens) {
  SeasonAnalysis a{};
  a.records = {record("2027-01-01", 0.2, 0.0, true, 0.010, 1.5, 0.90),
               record("2027-02-01", 0.4, 0.1, true, 0.030, 0.7, 0.95),
               record("2027-03-01", 0.4, 0.2, false, 9.000, -9.0, 9.00),  // no response: only its sun counts
               record("2027-04-01", 0.3, 0.0, true, 0.020, 0.2, 0.99)};
  const SeasonWorst w = season_worst(a);
  EXPECT_EQ(w.dates_found, 3u);
  EXPECT_EQ(w.dates_stable, 3u);
  EXPECT_EQ(w.pointing_error_mean, 1u);
  EXPECT_EQ(w.pointing_error_peak_to_peak, 1u);
  EXPECT_EQ(w.raise_rate, 3u);
  EXPECT_EQ(w.max_multiplier, 3u);
  EXPECT_EQ(w.sun_angle, 2u);  // ties with 2027-02-01 on the angle, longer eclipse
}

TEST(SeasonWorst, NoResponseLeavesOnlyTheSunAngle) {
  SeasonAnalysis a{};
  a.records = {record("2027-01-01", 0.2, 0.0, false, 0.0, 0.0, 0.0),
               record("2027-02-01", 0.5, 0.0, false, 0.0, 0.0, 0.0)};
  const SeasonWorst w = season_worst(a);
  EXPECT_EQ(w.dates_found, 0u);
  EXPECT_FALSE(w.pointing_error_mean);
  EXPECT_FALSE(w.raise_rate);
  EXPECT_FALSE(w.max_multiplier);
  EXPECT_EQ(w.sun_angle, 1u);
}

TEST(SeasonOptions, TheTorusOptionsAreCheckedNamingTheField) {
  SeasonOptions o;
  EXPECT_NO_THROW(o.validate());
  o.torus.nodes = 6;
  try {
    o.validate();
    ADD_FAILURE() << "an even node count was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'nodes' must be odd, got 6"), std::string::npos) << e.what();
  }
}

// A record's verdict and largest multiplier: its orbit's, or its torus's from the normal exponents.
TEST(SeasonRecord, ATorusRecordsVerdictAndMultiplierComeFromItsExponents) {
  SeasonRecord r = record("2027-01-01", 0.2, 0.0, true, 0.01, 1.0, 0.5);
  r.orbit.verdict = equilibria::Verdict::stable;
  EXPECT_EQ(record_verdict(r), equilibria::Verdict::stable);
  EXPECT_EQ(record_max_multiplier_modulus(r), 0.5);
  r.torus = periodic::InvariantTorus{};
  r.torus->normal_exponents = {0.1, -0.3, -1.0, -1.0, -2.0};
  r.torus->stable = false;
  EXPECT_EQ(record_verdict(r), equilibria::Verdict::unstable);
  EXPECT_DOUBLE_EQ(record_max_multiplier_modulus(r), std::exp(0.1));
}

}  // namespace
}  // namespace sailcone::season
