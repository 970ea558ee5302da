#include "sailcone/model/calendar.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace sailcone::model {

double julian_date(int year, int month, int day, int hour, int minute, double second) {
  // Fliegel & Van Flandern's integer algorithm for the day number, then the fraction of the day.
  const int a = (14 - month) / 12;
  const int y = year + 4800 - a;
  const int m = month + 12 * a - 3;
  const long jdn = day + (153 * m + 2) / 5 + 365L * y + y / 4 - y / 100 + y / 400 - 32045;
  return static_cast<double>(jdn) - 0.5 + (hour + (minute + second / 60.0) / 60.0) / 24.0;
}

namespace {

bool leap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int days_in_month(int y, int m) {
  static constexpr int d[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && leap(y) ? 29 : d[m - 1];
}

}  // namespace

double parse_iso8601_utc(std::string_view text, std::string_view key) {
  const auto fail = [&](std::string_view why) -> double {
    throw std::invalid_argument(fmt::format(
        "{}: must be a UTC date YYYY-MM-DD or YYYY-MM-DDThh:mm[:ss][Z] ({}), got \"{}\"", key, why, text));
  };
  std::string_view s = text;
  if (!s.empty() && s.back() == 'Z') s.remove_suffix(1);
  const auto field = [&](std::size_t at, std::size_t len, int lo, int hi, std::string_view name) {
    int v = 0;
    if (s.size() < at + len) fail(fmt::format("no {}", name));
    const char* b = s.data() + at;
    const auto [p, ec] = std::from_chars(b, b + len, v);
    if (ec != std::errc() || p != b + len) fail(fmt::format("the {} is not a number", name));
    if (v < lo || v > hi) fail(fmt::format("{} {} is outside [{}, {}]", name, v, lo, hi));
    return v;
  };
  const int year = field(0, 4, 0, 9999, "year");
  if (s.size() < 10 || s[4] != '-' || s[7] != '-') fail("the date is not YYYY-MM-DD");
  const int month = field(5, 2, 1, 12, "month");
  const int day = field(8, 2, 1, days_in_month(year, month), "day");
  int hour = 0, minute = 0;
  double second = 0.0;
  if (s.size() > 10) {
    if (s[10] != 'T' || s.size() < 16 || s[13] != ':') fail("the time is not Thh:mm");
    hour = field(11, 2, 0, 23, "hour");
    minute = field(14, 2, 0, 59, "minute");
    if (s.size() > 16) {
      if (s[16] != ':' || s.size() < 19) fail("the seconds are not :ss");
      const std::string rest(s.substr(17));
      std::size_t used = 0;
      try {
        second = std::stod(rest, &used);
      } catch (const std::exception&) {
        fail("the seconds are not a number");
      }
      if (used != rest.size() || !(second >= 0.0 && second < 60.0)) fail("the seconds are not in [0, 60)");
    }
  }
  return julian_date(year, month, day, hour, minute, second);
}

}  // namespace sailcone::model
