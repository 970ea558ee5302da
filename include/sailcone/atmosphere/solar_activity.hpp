// sailcone — the solar and geomagnetic activity that drives the NRLMSISE-00 atmosphere
// (atmosphere/nrlmsise00): the daily F10.7 of the previous day, its 81-day centred mean F10.7A
// and the daily Ap. Given three ways in a config (`environment.solar_activity`):
//  * the values themselves {f107, f107a, ap};
//  * a level: minimum, mean or maximum, the long-term reference activities of the ECSS space
//    environment standard (ECSS-E-ST-10-04C, Table 6-3): F10.7 = F10.7A = 65, 140, 250 sfu with
//    Ap = 0, 15, 45 (long-term: for analyses longer than a week, the standard's advice for drag);
//  * a profile: a monthly table of F10.7, F10.7A and Ap, the shipped prediction
//    (data/solar_activity/predicted_monthly.csv, its source named in the file) or a user table
//    in the same CSV form, read at a date (the orbit's epoch, or each season date) by linear
//    interpolation between the months' first days; a date outside the table is an error.
// Not in the paper, whose density is one number.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sailcone::atmosphere {

struct SolarActivity {
  double f107;   ///< [sfu] daily F10.7 of the previous day (1 sfu = 1e-22 W m^-2 Hz^-1)
  double f107a;  ///< [sfu] its 81-day centred mean
  double ap;     ///< [-] daily geomagnetic Ap
};

/// The range sailcone accepts: F10.7 and F10.7A in [50, 400] sfu (the observed record since
/// 1947 lies inside it; the model's F10.7 terms are a polynomial fitted to data there), Ap in
/// [0, 400] (the index's own scale).
inline constexpr double f107_min = 50.0;
inline constexpr double f107_max = 400.0;
inline constexpr double ap_min = 0.0;
inline constexpr double ap_max = 400.0;

/// Throws std::invalid_argument naming `key` + ".f107" (etc.), the range and the value.
void check_solar_activity(const SolarActivity& a, std::string_view key);

enum class SolarActivityLevel { minimum, mean, maximum };
[[nodiscard]] std::string_view solar_activity_level_label(SolarActivityLevel l);
[[nodiscard]] std::optional<SolarActivityLevel> solar_activity_level_from_label(std::string_view s);
[[nodiscard]] std::span<const std::string_view> solar_activity_level_labels();
[[nodiscard]] SolarActivity solar_activity_of(SolarActivityLevel l);

struct SolarActivityMonth {
  double jd;          ///< [d] the month's first day, 0 h UTC
  std::string month;  ///< "YYYY-MM"
  SolarActivity activity;
};

struct SolarActivityProfile {
  std::string name;                        ///< "predicted" for the shipped table, else the file's path as given
  std::string source;                      ///< the file's leading comment lines (where the numbers come from)
  std::vector<SolarActivityMonth> months;  ///< ascending, consecutive
};

/// The shipped predicted-cycle table (embedded at build time from its CSV).
[[nodiscard]] std::shared_ptr<const SolarActivityProfile> predicted_solar_activity_profile();
/// Parses the CSV form (comment lines '#', a header `month,ap,f107,f107a`, rows YYYY-MM with
/// consecutive months, values in range). Errors name `key`, the line and the value.
[[nodiscard]] SolarActivityProfile parse_solar_activity_profile(std::string_view text, std::string name,
                                                                std::string_view key);
// A table in a file is read by the config layer (config/solar_activity_file).
/// The activity at Julian date `jd`, interpolated between months; outside the table throws
/// std::invalid_argument naming `key`, the table's first and last month and the date.
[[nodiscard]] SolarActivity solar_activity_at(const SolarActivityProfile& p, double jd, std::string_view key);

/// The config's form of the activity: exactly one of values, level, profile.
struct SolarActivitySpec {
  enum class Kind { values, level, profile };
  Kind kind = Kind::level;
  SolarActivity values{140.0, 140.0, 15.0};
  SolarActivityLevel level = SolarActivityLevel::mean;
  std::shared_ptr<const SolarActivityProfile> profile;
  [[nodiscard]] bool needs_date() const { return kind == Kind::profile; }
  /// The activity at `jd` (only a profile reads it; a profile without a date is an error
  /// naming `key`).
  [[nodiscard]] SolarActivity at(std::optional<double> jd, std::string_view key) const;
  /// "level mean", "f107 150, f107a 150, ap 4", "profile predicted": for reports.
  [[nodiscard]] std::string describe() const;
};

}  // namespace sailcone::atmosphere
