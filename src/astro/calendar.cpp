#include "sailcone/astro/calendar.hpp"
#include "sailcone/exceptions.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace sailcone::astro {

namespace {

namespace chr = std::chrono;

/// [d] The Julian day number of 1970-01-01 (noon), the epoch of std::chrono::sys_days.
constexpr long unix_epoch_jdn = 2440588;

}  // namespace

double julian_date(int year, int month, int day, int hour, int minute, double second) {
  // The civil calendar is C++20's <chrono> (Howard Hinnant's date library, standardized):
  // proleptic Gregorian both ways, as ISO 8601 is.
  const chr::sys_days d{chr::year{year} / chr::month{static_cast<unsigned>(month)} /
                        chr::day{static_cast<unsigned>(day)}};
  const long jdn = unix_epoch_jdn + static_cast<long>(d.time_since_epoch().count());
  return static_cast<double>(jdn) - 0.5 + (hour + (minute + second / 60.0) / 60.0) / 24.0;
}

namespace {

bool leap(int y) {
  return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
}

int days_in_month(int y, int m) {
  static constexpr int d[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && leap(y) ? 29 : d[m - 1];
}

}  // namespace

double parse_iso8601_utc(std::string_view text, std::string_view key) {
  const auto fail = [&](std::string_view why) -> double {
    throw input_error(
        fmt::format("{}: must be a UTC date YYYY-MM-DD or YYYY-MM-DDThh:mm[:ss][Z] ({}), got \"{}\"", key, why, text));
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
      // ss or ss.fff: digits only (no sign, space, exponent or hexadecimal, which a general
      // number reader would take).
      const std::string_view rest = s.substr(17);
      const std::size_t dot = rest.find('.');
      const auto digits = [](std::string_view d) {
        return !d.empty() && d.find_first_not_of("0123456789") == std::string_view::npos;
      };
      if (!digits(rest.substr(0, std::min(dot, rest.size()))) ||
          rest.substr(0, std::min(dot, rest.size())).size() != 2 ||
          (dot != std::string_view::npos && !digits(rest.substr(dot + 1)))) {
        fail("the seconds are not ss or ss.fff");
      }
      const auto [p, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), second, std::chars_format::fixed);
      if (ec != std::errc() || p != rest.data() + rest.size() || !(second >= 0.0 && second < 60.0)) {
        fail("the seconds are not in [0, 60)");
      }
    }
  }
  return julian_date(year, month, day, hour, minute, second);
}

}  // namespace sailcone::astro

namespace sailcone::astro {

std::string iso8601_utc(double jd) {
  // Round to the second first, so 23:59:59.7 becomes the next day's 00:00:00.
  const double seconds_total = std::round((jd + 0.5) * 86400.0);
  const double day_number = std::floor(seconds_total / 86400.0);
  long sec = static_cast<long>(seconds_total - day_number * 86400.0);
  // The same calendar as the reader's (proleptic Gregorian): Meeus' inverse switched to the
  // Julian calendar before 1582-10-15, so 1000-03-01 was read and then printed as 1000-02-24.
  const chr::year_month_day ymd{chr::sys_days{chr::days{static_cast<long>(day_number) - unix_epoch_jdn}}};
  const int year = static_cast<int>(ymd.year());
  const unsigned month = static_cast<unsigned>(ymd.month());
  const unsigned day = static_cast<unsigned>(ymd.day());
  const long hh = sec / 3600;
  sec -= hh * 3600;
  const long mm = sec / 60;
  sec -= mm * 60;
  return fmt::format("{:04d}-{:02d}-{:02d}T{:02d}:{:02d}:{:02d}Z", year, month, day, hh, mm, sec);
}

}  // namespace sailcone::astro
