// Solar activity for NRLMSISE-00: the ECSS levels, the range check, the monthly profile (its
// CSV form, the shipped table and its source, interpolation, dates outside it).
#include "sailcone/atmosphere/solar_activity.hpp"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "sailcone/astro/calendar.hpp"

namespace sailcone::atmosphere {
namespace {

std::string error_of(auto f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SolarActivity, LevelsAreTheEcssLongTermValues) {
  // ECSS-E-ST-10-04C Table 6-3, long-term: 65/0, 140/15, 250/45.
  EXPECT_EQ(solar_activity_of(SolarActivityLevel::minimum).f107, 65.0);
  EXPECT_EQ(solar_activity_of(SolarActivityLevel::minimum).ap, 0.0);
  EXPECT_EQ(solar_activity_of(SolarActivityLevel::mean).f107a, 140.0);
  EXPECT_EQ(solar_activity_of(SolarActivityLevel::mean).ap, 15.0);
  EXPECT_EQ(solar_activity_of(SolarActivityLevel::maximum).f107, 250.0);
  EXPECT_EQ(solar_activity_of(SolarActivityLevel::maximum).ap, 45.0);
  EXPECT_EQ(solar_activity_level_from_label("maximum"), SolarActivityLevel::maximum);
  EXPECT_FALSE(solar_activity_level_from_label("max").has_value());
}

TEST(SolarActivity, OutOfRangeIsRefusedWithKeyRangeAndValue) {
  EXPECT_EQ(error_of([] {
              check_solar_activity({40.0, 150.0, 4.0}, "k");
            }),
            "k.f107: must be in [50, 400] sfu, got 40");
  EXPECT_EQ(error_of([] {
              check_solar_activity({150.0, 401.0, 4.0}, "k");
            }),
            "k.f107a: must be in [50, 400] sfu, got 401");
  EXPECT_EQ(error_of([] { check_solar_activity({150.0, 150.0, -1.0}, "k"); }), "k.ap: must be in [0, 400], got -1");
  EXPECT_EQ(error_of([] { check_solar_activity({150.0, 150.0, 4.0}, "k"); }), "");
}

TEST(SolarActivity, ShippedProfileNamesItsSourceAndCoversItsMonths) {
  const auto p = predicted_solar_activity_profile();
  ASSERT_TRUE(p);
  EXPECT_EQ(p->name, "predicted");
  EXPECT_NE(p->source.find("CelesTrak"), std::string::npos);
  EXPECT_EQ(p->months.front().month, "2027-02");
  EXPECT_EQ(p->months.back().month, "2041-12");
  EXPECT_EQ(p->months.size(), 179u);
  // on a month's first day the month's values, between months the straight line
  const double jd = astro::julian_date(2027, 2, 1);
  EXPECT_EQ(solar_activity_at(*p, jd, "k").f107, 125.8);
  const double mid = 0.5 * (astro::julian_date(2027, 2, 1) + astro::julian_date(2027, 3, 1));
  EXPECT_NEAR(solar_activity_at(*p, mid, "k").f107, 0.5 * (125.8 + 123.1), 1e-12);
  EXPECT_EQ(
      error_of([&] { (void)solar_activity_at(*p, astro::julian_date(2045, 1, 1), "orbit.epoch"); }),
      "orbit.epoch: the date 2045-01-01T00:00:00Z is outside the solar-activity profile \"predicted\" (must be in "
      "[2027-02-01, 2041-12-01])");
}

TEST(SolarActivity, UserTablesAreCheckedLineByLine) {
  const std::string good = "# my table\nmonth,ap,f107,f107a\n2030-12,10,80,81\n2031-01,12,90,91\n";
  const auto p = parse_solar_activity_profile(good, "mine.csv", "k");
  EXPECT_EQ(p.source, "my table");
  EXPECT_EQ(p.months.size(), 2u);
  EXPECT_EQ(p.months[1].activity.ap, 12.0);
  EXPECT_EQ(error_of([] { (void)parse_solar_activity_profile("month,f107,ap,f107a\n", "x", "k"); }),
            "k: line 1: the header must be \"month,ap,f107,f107a\", got \"month,f107,ap,f107a\"");
  EXPECT_EQ(error_of([] {
              (void)parse_solar_activity_profile("month,ap,f107,f107a\n2030-01,10,80,81\n2030-03,10,80,81\n", "x", "k");
            }),
            "k: line 3: months must be consecutive, got 2030-03 after 2030-01");
  EXPECT_EQ(error_of([] {
              (void)parse_solar_activity_profile("month,ap,f107,f107a\n2030-01,10,30,81\n2030-02,10,80,81\n", "x", "k");
            }),
            "k (line 2, 2030-01).f107: must be in [50, 400] sfu, got 30");
  EXPECT_EQ(error_of([] { (void)parse_solar_activity_profile("month,ap,f107,f107a\n2030-13,10,80,81\n", "x", "k"); }),
            "k: line 2: the month must be YYYY-MM, got \"2030-13\"");
  EXPECT_EQ(
      error_of([] { (void)parse_solar_activity_profile("month,ap,f107,f107a\n2030-01,10,eighty,81\n", "x", "k"); }),
      "k: line 2: not a number: \"eighty\"");
}

TEST(SolarActivity, ASpreadsheetsByteOrderMarkIsAcceptedAndLongInputIsCut) {
  // Issue 32 item 14.
  const auto p = parse_solar_activity_profile("\xEF\xBB\xBFmonth,ap,f107,f107a\n2030-01,10,80,81\n2030-02,11,82,83\n",
                                              "sheet.csv", "k");
  EXPECT_EQ(p.months.size(), 2u);
  const std::string huge(1 << 20, 'x');
  try {
    (void)parse_solar_activity_profile(huge, "x", "k");
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_LT(std::string(e.what()).size(), 400u);
    EXPECT_NE(std::string(e.what()).find("(1048576 characters)"), std::string::npos)
        << std::string(e.what()).substr(0, 300);
  }
}

}  // namespace
}  // namespace sailcone::atmosphere
