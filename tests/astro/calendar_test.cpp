// Dates: Julian dates of known instants, and ISO 8601 text refused with the key, the forms and
// the text.
#include "sailcone/astro/calendar.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace sailcone::astro {
namespace {

TEST(Calendar, JulianDatesOfKnownInstants) {
  EXPECT_DOUBLE_EQ(julian_date(2000, 1, 1, 12), 2451545.0);              // J2000.0
  EXPECT_DOUBLE_EQ(julian_date(1992, 10, 13), 2448908.5);                // Meeus, Example 25.a
  EXPECT_DOUBLE_EQ(julian_date(1957, 10, 4, 19, 26, 24.0), 2436116.31);  // Meeus, Example 7.a
  EXPECT_DOUBLE_EQ(parse_iso8601_utc("2000-01-01T12:00:00Z", "epoch"), 2451545.0);
  EXPECT_DOUBLE_EQ(parse_iso8601_utc("2000-01-01T12:00", "epoch"), 2451545.0);
  EXPECT_DOUBLE_EQ(parse_iso8601_utc("1992-10-13", "epoch"), 2448908.5);
  EXPECT_NEAR(parse_iso8601_utc("2024-02-29T06:30:30.5Z", "epoch") - julian_date(2024, 2, 29), (6.5 + 30.5 / 3600) / 24,
              1e-9);
}

TEST(Calendar, BadDatesNameTheKeyAndTheText) {
  for (const char* bad : {"2024-13-01", "2023-02-29", "2024-1-01", "2024-01-01T25:00", "2024-01-01 12:00",
                          "2024-01-01T12:00+02:00", "yesterday", "", "2024-01-01T12:00:60"}) {
    try {
      (void)parse_iso8601_utc(bad, "orbit.epoch");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const std::invalid_argument& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("orbit.epoch: must be a UTC date YYYY-MM-DD", 0), 0u) << m;
      EXPECT_NE(m.find(std::string("got \"") + bad + "\""), std::string::npos) << m;
    }
  }
}

TEST(Calendar, DatesPrintBackAsTheyWereRead) {
  // Meeus' Example 7.c: JD 2436116.31 is 1957 October 4.81 (Sputnik), 19:26:24 UTC.
  EXPECT_EQ(iso8601_utc(2436116.31), "1957-10-04T19:26:24Z");
  EXPECT_EQ(iso8601_utc(j2000), "2000-01-01T12:00:00Z");
  for (const char* text :
       {"2024-02-29T00:00:00Z", "2027-03-20T06:30:15Z", "1999-12-31T23:59:59Z", "2049-12-31T00:00:00Z"}) {
    EXPECT_EQ(iso8601_utc(parse_iso8601_utc(text, "t")), text);
  }
  // Issue 29 item 6: before 1582-10-15 the printer used the Julian calendar while the reader is
  // proleptic Gregorian, so 1000-03-01 came back as 1000-02-24. Both are Gregorian now; the
  // Julian day number of 1000-03-01 (Gregorian) is 2086362 (Fliegel & Van Flandern's formula by
  // hand: a = 0, y = 5800, m = 0, 1 + 2/5 + 365*5800 + 1450 - 58 + 14 - 32045 = 2086362; Python's
  // proleptic Gregorian date(1000, 3, 1).toordinal() + 1721425 agrees).
  EXPECT_DOUBLE_EQ(parse_iso8601_utc("1000-03-01", "t"), 2086362.0 - 0.5);
  for (const char* text : {"1000-03-01T00:00:00Z", "0000-01-01T00:00:00Z", "1582-10-04T12:00:00Z",
                           "1582-10-15T00:00:00Z", "0400-02-29T23:59:59Z", "9999-12-31T00:00:00Z"}) {
    EXPECT_EQ(iso8601_utc(parse_iso8601_utc(text, "t")), text);
  }
  // Rounding to the second carries into the next day.
  EXPECT_EQ(iso8601_utc(julian_date(2026, 12, 31, 23, 59, 59.7)), "2027-01-01T00:00:00Z");
}

TEST(Calendar, SecondsAreDigitsOnly) {
  // Issue 32 item 13: the seconds once went through a general number reader, which takes a
  // sign, a space, an exponent or hexadecimal.
  for (const char* bad :
       {"2027-03-20T00:00:0x1p3", "2027-03-20T00:00: 1", "2027-03-20T00:00:1e1", "2027-03-20T00:00:+1",
        "2027-03-20T00:00:5.", "2027-03-20T00:00:05.x", "2027-03-20T00:00:60"}) {
    EXPECT_THROW((void)parse_iso8601_utc(bad, "from"), std::invalid_argument) << bad;
  }
  EXPECT_DOUBLE_EQ(parse_iso8601_utc("2027-03-20T00:00:05.5Z", "from"), julian_date(2027, 3, 20, 0, 0, 5.5));
  EXPECT_DOUBLE_EQ(parse_iso8601_utc("2027-03-20T00:00:59", "from"), julian_date(2027, 3, 20, 0, 0, 59.0));
}

}  // namespace
}  // namespace sailcone::astro
