#include "sailcone/atmosphere/solar_activity.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "sailcone/astro/calendar.hpp"
#include "sailcone/exceptions.hpp"

namespace sailcone::atmosphere {

std::string_view embedded_predicted_solar_activity();  // generated from the shipped CSV

namespace {

constexpr std::array<std::string_view, 3> level_labels{"minimum", "mean", "maximum"};

[[noreturn]] void fail(std::string_view key, const std::string& what) {
  throw input_error(fmt::format("{}: {}", key, what));
}

void check_in(double v, double lo, double hi, std::string_view key, std::string_view unit) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    fail(key, fmt::format("must be in [{}, {}]{}, got {}", lo, hi, unit, v));
  }
}

/// Input echoed in a message: at most 200 characters (a 1 MB line is not repeated whole).
std::string quoted(std::string_view s) {
  if (s.size() <= 200) return std::string(s);
  return fmt::format("{}... ({} characters)", s.substr(0, 200), s.size());
}

double parse_number(std::string_view field, std::string_view key, std::size_t line) {
  double v = 0.0;
  const auto* end = field.data() + field.size();
  const auto r = std::from_chars(field.data(), end, v);
  if (r.ec != std::errc{} || r.ptr != end) fail(key, fmt::format("line {}: not a number: \"{}\"", line, quoted(field)));
  return v;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace

void check_solar_activity(const SolarActivity& a, std::string_view key) {
  check_in(a.f107, f107_min, f107_max, fmt::format("{}.f107", key), " sfu");
  check_in(a.f107a, f107_min, f107_max, fmt::format("{}.f107a", key), " sfu");
  check_in(a.ap, ap_min, ap_max, fmt::format("{}.ap", key), "");
}

std::string_view solar_activity_level_label(SolarActivityLevel l) {
  return level_labels[static_cast<std::size_t>(l)];
}

std::optional<SolarActivityLevel> solar_activity_level_from_label(std::string_view s) {
  for (std::size_t i = 0; i < level_labels.size(); ++i) {
    if (level_labels[i] == s) return static_cast<SolarActivityLevel>(i);
  }
  return std::nullopt;
}

std::span<const std::string_view> solar_activity_level_labels() {
  return level_labels;
}

SolarActivity solar_activity_of(SolarActivityLevel l) {
  switch (l) {
    case SolarActivityLevel::minimum:
      return {65.0, 65.0, 0.0};
    case SolarActivityLevel::mean:
      return {140.0, 140.0, 15.0};
    case SolarActivityLevel::maximum:
      return {250.0, 250.0, 45.0};
  }
  return {140.0, 140.0, 15.0};
}

SolarActivityProfile parse_solar_activity_profile(std::string_view text, std::string name, std::string_view key) {
  SolarActivityProfile p;
  p.name = std::move(name);
  std::size_t line_no = 0;
  bool header = false;
  // A spreadsheet's UTF-8 export starts with a byte-order mark: not part of the header.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view raw = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    if (line.front() == '#') {
      if (!header) {
        if (!p.source.empty()) p.source.push_back('\n');
        p.source.append(trim(line.substr(1)));
      }
      continue;
    }
    if (!header) {
      if (line != "month,ap,f107,f107a") {
        fail(key,
             fmt::format("line {}: the header must be \"month,ap,f107,f107a\", got \"{}\"", line_no, quoted(line)));
      }
      header = true;
      continue;
    }
    std::array<std::string_view, 4> f{};
    std::string_view rest = line;
    for (std::size_t i = 0; i < 4; ++i) {
      const std::size_t comma = rest.find(',');
      if ((comma == std::string_view::npos) != (i == 3)) {
        fail(key, fmt::format("line {}: must have 4 fields (month,ap,f107,f107a), got \"{}\"", line_no, quoted(line)));
      }
      f[i] = trim(rest.substr(0, comma));
      rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    }
    const std::string_view m = f[0];
    int year = 0, month = 0;
    if (m.size() != 7 || m[4] != '-' || std::from_chars(m.data(), m.data() + 4, year).ec != std::errc{} ||
        std::from_chars(m.data() + 5, m.data() + 7, month).ec != std::errc{} || month < 1 || month > 12) {
      fail(key, fmt::format("line {}: the month must be YYYY-MM, got \"{}\"", line_no, quoted(m)));
    }
    SolarActivityMonth row;
    row.jd = astro::julian_date(year, month, 1);
    row.month = std::string(m);
    row.activity = {parse_number(f[2], key, line_no), parse_number(f[3], key, line_no),
                    parse_number(f[1], key, line_no)};
    check_solar_activity(row.activity, fmt::format("{} (line {}, {})", key, line_no, m));
    if (!p.months.empty()) {
      const auto& prev = p.months.back();
      const int py = std::stoi(prev.month.substr(0, 4)), pm = std::stoi(prev.month.substr(5, 2));
      const bool next = (year == py && month == pm + 1) || (year == py + 1 && month == 1 && pm == 12);
      if (!next) fail(key, fmt::format("line {}: months must be consecutive, got {} after {}", line_no, m, prev.month));
    }
    p.months.push_back(std::move(row));
  }
  if (p.months.size() < 2) fail(key, fmt::format("needs at least two months, got {}", p.months.size()));
  return p;
}

std::shared_ptr<const SolarActivityProfile> predicted_solar_activity_profile() {
  static const auto shipped = std::make_shared<const SolarActivityProfile>(
      parse_solar_activity_profile(embedded_predicted_solar_activity(), "predicted", "predicted solar-activity table"));
  return shipped;
}

SolarActivity solar_activity_at(const SolarActivityProfile& p, double jd, std::string_view key) {
  const auto& m = p.months;
  if (!(jd >= m.front().jd && jd <= m.back().jd)) {
    fail(key, fmt::format("the date {} is outside the solar-activity profile \"{}\" (must be in [{}-01, {}-01])",
                          astro::iso8601_utc(jd), p.name, m.front().month, m.back().month));
  }
  std::size_t i = 0;
  while (i + 2 < m.size() && jd >= m[i + 1].jd) ++i;
  const double w = (jd - m[i].jd) / (m[i + 1].jd - m[i].jd);
  const auto lerp = [w](double a, double b) { return a + w * (b - a); };
  const SolarActivity& a = m[i].activity;
  const SolarActivity& b = m[i + 1].activity;
  return {lerp(a.f107, b.f107), lerp(a.f107a, b.f107a), lerp(a.ap, b.ap)};
}

SolarActivity SolarActivitySpec::at(std::optional<double> jd, std::string_view key) const {
  switch (kind) {
    case Kind::values:
      return values;
    case Kind::level:
      return solar_activity_of(level);
    case Kind::profile:
      if (!jd) {
        fail(key,
             "a profile needs a date: place the orbit with orbit.epoch (and its inclination and node), "
             "or give the activity as {\"level\": ...} or {\"f107\", \"f107a\", \"ap\"}");
      }
      return solar_activity_at(*profile, *jd, key);
  }
  return values;
}

std::string SolarActivitySpec::describe() const {
  switch (kind) {
    case Kind::values:
      return fmt::format("f107 {} sfu, f107a {} sfu, ap {}", values.f107, values.f107a, values.ap);
    case Kind::level:
      return fmt::format("level {}", solar_activity_level_label(level));
    case Kind::profile:
      return fmt::format("profile {}", profile ? profile->name : "?");
  }
  return {};
}

}  // namespace sailcone::atmosphere
