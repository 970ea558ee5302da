// libFuzzer target: a solar-activity profile CSV (atmosphere/solar_activity), as
// environment.solar_activity.profile reads it. Any input must end in a profile or a
// std::invalid_argument whose message names the key. A profile must hold consecutive
// ascending months with finite, in-range values, and the activity interpolated at every
// month's second day (the last month's first) must be finite; a date outside the table must
// be refused naming the key.
// Anything else (another exception, a crash, a sanitizer report, a hang) is a finding.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "sailcone/atmosphere/solar_activity.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sailcone::model;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  SolarActivityProfile p;
  try {
    p = parse_solar_activity_profile(text, "fuzz.csv", "environment.solar_activity.profile");
  } catch (const std::invalid_argument& e) {
    if (std::string_view(e.what()).find("environment.solar_activity.profile") == std::string_view::npos) std::abort();
    // Quoted input is cut: no message carries a whole long line.
    if (std::string_view(e.what()).size() > 2000) std::abort();
    return 0;
  }
  if (p.months.empty()) std::abort();
  for (std::size_t i = 0; i < p.months.size(); ++i) {
    const SolarActivityMonth& m = p.months[i];
    const SolarActivity& v = m.activity;
    if (!std::isfinite(v.f107) || !std::isfinite(v.f107a) || !std::isfinite(v.ap)) std::abort();
    if (i > 0 && !(p.months[i].jd > p.months[i - 1].jd)) std::abort();
    // The table holds from its first month's first day to its last month's first day.
    const SolarActivity a = solar_activity_at(p, i + 1 < p.months.size() ? m.jd + 1.0 : m.jd, "to");
    if (!std::isfinite(a.f107) || !std::isfinite(a.f107a) || !std::isfinite(a.ap)) std::abort();
  }
  try {
    (void)solar_activity_at(p, p.months.front().jd - 400.0, "from");
    std::abort();  // a year before the table is outside it
  } catch (const std::invalid_argument& e) {
    if (std::string_view(e.what()).rfind("from", 0) != 0) std::abort();
  }
  return 0;
}
