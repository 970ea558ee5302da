// sailcone — dates: ISO 8601 UTC text to a Julian date, the time scale the solar ephemeris
// (astro/solar_ephemeris) is written in. UTC is used for TT (they differ by about 69 s, which
// moves the sun by 0.0008 deg, a tenth of the ephemeris' own error). Not in the paper.
#pragma once

#include <string>
#include <string_view>

namespace sailcone::astro {

/// [d] Julian date of a proleptic Gregorian civil date and time (UTC).
[[nodiscard]] double julian_date(int year, int month, int day, int hour = 0, int minute = 0, double second = 0.0);

/// [d] Julian date of "YYYY-MM-DD", "YYYY-MM-DDThh:mm", "YYYY-MM-DDThh:mm:ss[.s]" with an
/// optional trailing "Z". Throws std::invalid_argument naming `key`, the accepted forms and the
/// text received for anything else (a month 13, February 30, a missing field, an offset).
[[nodiscard]] double parse_iso8601_utc(std::string_view text, std::string_view key);

/// The UTC date and time of Julian date `jd` [d], rounded to the second, as
/// "YYYY-MM-DDThh:mm:ssZ", in the proleptic Gregorian calendar that parse_iso8601_utc reads
/// (C++20 <chrono>'s civil calendar), so every date prints back as it was read.
[[nodiscard]] std::string iso8601_utc(double jd);

/// [d] J2000.0, 2000 January 1 12:00 TT.
inline constexpr double j2000 = 2451545.0;

}  // namespace sailcone::astro
