#include "sailcone/output/season_output.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/astro/calendar.hpp"
#include "sailcone/constants.hpp"

namespace sailcone::output {

namespace {

constexpr double deg = constants::deg_per_rad;

ojson or_null(bool have, double v) {
  return have ? ojson(v) : ojson(nullptr);
}

ojson record_json(const season::SeasonRecord& r) {
  ojson j;
  j["date"] = r.date;
  j["julian_date"] = r.jd;
  j["sun_angle_to_orbit_normal_deg"] = r.sun_angle_to_orbit_normal * deg;
  j["solar_beta_angle_deg"] = r.beta * deg;
  j["beta_angle_deg"] = r.beta * deg;  // deprecated: the old name of solar_beta_angle_deg, for one release
  j["sun_azimuth_from_node_deg"] = r.sun_azimuth * deg;
  j["raan_deg"] = r.raan * deg;
  j["eclipse_fraction"] = r.eclipse_fraction;
  j["eclipse_entry_latitude_argument_deg"] = or_null(std::isfinite(r.eclipse_entry), r.eclipse_entry * deg);
  j["eclipse_exit_latitude_argument_deg"] = or_null(std::isfinite(r.eclipse_exit), r.eclipse_exit * deg);
  j["found"] = r.found;
  j["pointing_error_mean_deg"] = or_null(r.found, r.pointing_error_mean * deg);
  j["pointing_error_max_deg"] = or_null(r.found, r.pointing_error_max * deg);
  j["pointing_error_peak_to_peak_deg"] = or_null(r.found, r.pointing_error_peak_to_peak * deg);
  j["cone_angle_mean_deg"] = or_null(r.found, r.cone_mean * deg);
  j["stable"] = r.found ? ojson(r.stable) : ojson(nullptr);
  j["verdict"] = r.found ? ojson(equilibria::verdict_label(season::record_verdict(r))) : ojson("lost");
  j["max_multiplier_modulus"] = or_null(r.found, season::record_max_multiplier_modulus(r));
  j["raise_rate_km_per_day"] = or_null(r.found && std::isfinite(r.raise_rate_km_per_day), r.raise_rate_km_per_day);
  j["subharmonic"] = r.found && !r.torus ? ojson(r.orbit.subharmonic) : ojson(nullptr);
  if (r.torus) {
    const periodic::InvariantTorus& t = *r.torus;
    j["torus"] = {{"termination", periodic::to_string(t.termination)},
                  {"nodes", t.nodes},
                  {"residual", t.residual},
                  {"off_node_error", t.off_node_error},
                  {"rotation_number_turns_per_orbit", t.rotation_number},
                  {"normal_exponents_per_orbit", t.normal_exponents},
                  {"tangent_exponent_per_orbit", t.tangent_exponent}};
  }
  j["newton_substeps"] = r.substeps;
  j["jumped"] = r.jumped;
  if (r.activity) {
    j["solar_activity"] = {{"f107", r.activity->f107}, {"f107a", r.activity->f107a}, {"ap", r.activity->ap}};
    j["density"] = r.density;
  }
  if (r.robust) {
    const season::SeasonRobust& ro = *r.robust;
    if (!ro.error.empty()) {
      j["robust"] = {{"error", ro.error}};
    } else {
      ojson w = ojson::object();
      for (const auto& [name, v] : ro.worst_point) w[name] = v;
      j["robust"] = {{"found", ro.found},
                     {"confirmed", ro.confirmed},
                     {"gain", ro.gain},
                     {"held", ro.held},
                     {"worst_pointing_error_deg", ro.worst_pointing_error * deg},
                     {"worst_case", w}};
    }
  }
  return j;
}

ojson intervals_json(const season::SeasonAnalysis& a, const std::vector<season::SeasonInterval>& v) {
  ojson out = ojson::array();
  for (const season::SeasonInterval& i : v) {
    out.push_back({{"from", a.records[i.first].date}, {"to", a.records[i.last].date}, {"dates", i.last - i.first + 1}});
  }
  return out;
}

}  // namespace

ojson season_document(const config::SimulationSpec& spec, const season::SeasonAnalysis& a,
                      const season::SeasonOptions& options) {
  ojson j = document_header("sailcone.season");
  j["case"] = case_json(spec.c);
  const std::string response =
      a.quasi_periodic
          ? "the invariant torus of the quasi-periodic response (the invariant circle of the full rigid body's "
            "once-per-orbit map, a graph over the spin angle, by trigonometric collocation; stability from its "
            "normal Lyapunov exponents; statistics as time averages over the torus) continued from date to date by "
            "Newton from the previous date's torus (date step halved to 1/32 when it fails); a lost torus is "
            "re-acquired by simulating the full rigid body " +
                std::to_string(options.settle_orbits) + " orbits and computing the torus from there"
          : "the orbit-periodic response (multiple shooting on the reduced dynamics, Floquet multipliers) "
            "continued from date to date by Newton from the previous date's nodes (date step halved to 1/32 "
            "when it fails); a lost response is re-acquired by propagating the attitude " +
                std::to_string(options.settle_orbits) + " orbits and shooting from there";
  j["method"] = {{"geometry",
                  "low-precision solar ephemeris (Astronomical Almanac); J2 drift of the node and perigee from "
                  "orbit.epoch; cylindrical Earth shadow"},
                 {"response", response},
                 {"raise_rate",
                  a.quasi_periodic
                      ? "Gauss' equation for da/dt with the flat-plate solar force (off in shadow) and drag, averaged "
                        "over one orbit from each of 3M points of the torus and then over the circle map's iterates "
                        "(the time average over the torus)"
                      : "Gauss' equation for da/dt with the flat-plate solar force (off in shadow) and drag, averaged "
                        "over the response's period"},
                 {"frozen_within_a_date", "the sun and the node over one period"},
                 {"solar_pressure", "the 1 AU value on every date"},
                 {"step_days", options.step_days},
                 {"newton_tolerance", options.solver.tolerance},
                 {"marginal_tolerance", options.solver.marginal_tolerance}};
  j["start"] = a.start;
  if (a.quasi_periodic) {
    j["quasi_periodic"] = true;
    j["quasi_periodic_reason"] = a.quasi_periodic_reason;
    j["max_multiplier_modulus_of_a_torus"] =
        "exp of the largest normal Lyapunov exponent per orbit: the modulus of the per-orbit multiplier whose growth "
        "that exponent is";
  }
  j["reference_n_L"] = ojson::array({a.reference_L.x(), a.reference_L.y(), a.reference_L.z()});
  j["reference_source"] = a.reference_source;
  j["orbit_period"] = a.period;
  j["deprecated"] = {{"beta_angle_deg",
                      "the records' and season.csv's old name of solar_beta_angle_deg (the orbit's solar beta "
                      "angle, not the sail's cone angle beta); removed in the next release"}};
  j["units"] = {{"*_deg", "deg"},
                {"raise_rate_km_per_day", "km/day"},
                {"orbit_period", "s"},
                {"julian_date", "d (UTC)"},
                {"eclipse_fraction", "of the anomalistic period"}};
  ojson recs = ojson::array();
  for (const season::SeasonRecord& r : a.records) recs.push_back(record_json(r));
  j["records"] = std::move(recs);
  ojson ev = ojson::array();
  for (const season::SeasonEvent& e : a.events) {
    ev.push_back({{"type", e.type}, {"from", e.from_date}, {"to", e.to_date}, {"detail", e.detail}});
  }
  j["events"] = std::move(ev);
  j["lost_intervals"] = intervals_json(a, a.lost);
  j["unstable_intervals"] = intervals_json(a, a.unstable);
  // The worst of the season, as a trade ranks it, each with its date.
  const season::SeasonWorst w = season::season_worst(a);
  const auto at = [&](const std::optional<std::size_t>& i, auto value) {
    return i ? ojson(value(a.records[*i])) : ojson(nullptr);
  };
  const auto date = [&](const std::optional<std::size_t>& i) { return i ? ojson(a.records[*i].date) : ojson(nullptr); };
  j["summary"] = {
      {"dates", a.records.size()},
      {"dates_found", w.dates_found},
      {"dates_stable", w.dates_stable},
      {"stable_all_season", w.dates_stable == a.records.size()},
      {"worst_pointing_error_mean_deg",
       at(w.pointing_error_mean, [](const season::SeasonRecord& r) { return r.pointing_error_mean * deg; })},
      {"worst_pointing_error_mean_date", date(w.pointing_error_mean)},
      {"worst_pointing_error_peak_to_peak_deg",
       at(w.pointing_error_peak_to_peak,
          [](const season::SeasonRecord& r) { return r.pointing_error_peak_to_peak * deg; })},
      {"worst_pointing_error_peak_to_peak_date", date(w.pointing_error_peak_to_peak)},
      {"worst_raise_rate_km_per_day",
       at(w.raise_rate, [](const season::SeasonRecord& r) { return r.raise_rate_km_per_day; })},
      {"worst_raise_rate_date", date(w.raise_rate)},
      {"worst_max_multiplier_modulus",
       at(w.max_multiplier, [](const season::SeasonRecord& r) { return season::record_max_multiplier_modulus(r); })},
      {"worst_max_multiplier_date", date(w.max_multiplier)},
      {"largest_sun_angle_to_orbit_normal_deg",
       at(w.sun_angle, [](const season::SeasonRecord& r) { return r.sun_angle_to_orbit_normal * deg; })},
      {"largest_sun_angle_date", date(w.sun_angle)}};
  return j;
}

void write_season_csv(std::ostream& out, const season::SeasonAnalysis& a) {
  // beta_angle_deg is the deprecated name of solar_beta_angle_deg (the orbit's, not the sail's
  // cone angle), kept one release at its old place; the new column is last of the fixed ones.
  out << "date,julian_date,sun_angle_to_orbit_normal_deg,beta_angle_deg,sun_azimuth_from_node_deg,raan_deg,"
         "eclipse_fraction,eclipse_entry_latitude_argument_deg,eclipse_exit_latitude_argument_deg,found,pointing_error_mean_deg,pointing_error_max_deg,pointing_error_peak_to_peak_deg,"
         "cone_angle_mean_deg,stable,max_multiplier_modulus,raise_rate_km_per_day,jumped,solar_beta_angle_deg";
  // Columns that only some configs have (nrlmsise00's activity; a robust gain per date).
  const bool activity = !a.records.empty() && a.records.front().activity;
  const bool robust = !a.records.empty() && a.records.front().robust;
  if (activity) out << ",f107,f107a,ap,density_kg_per_m3";
  if (robust) out << ",robust_found,robust_k_min_N_m_per_rad,robust_held,robust_worst_pointing_error_deg,robust_error";
  out << "\n";
  for (const season::SeasonRecord& r : a.records) {
    auto cell = [](double v) { return std::isfinite(v) ? fmt::format("{}", v * deg) : std::string(); };
    out << fmt::format("{},{},{},{},{},{},{},{},{},{}", r.date, r.jd, r.sun_angle_to_orbit_normal * deg, r.beta * deg,
                       r.sun_azimuth * deg, r.raan * deg, r.eclipse_fraction, cell(r.eclipse_entry),
                       cell(r.eclipse_exit), r.found ? "true" : "false");
    if (r.found) {
      out << fmt::format(",{},{},{},{},{},{},{}", r.pointing_error_mean * deg, r.pointing_error_max * deg,
                         r.pointing_error_peak_to_peak * deg, r.cone_mean * deg, r.stable ? "true" : "false",
                         season::record_max_multiplier_modulus(r),
                         std::isfinite(r.raise_rate_km_per_day) ? fmt::format("{}", r.raise_rate_km_per_day) : "");
    } else {
      out << ",,,,,,,";
    }
    out << "," << (r.jumped ? "true" : "false") << fmt::format(",{}", r.beta * deg);
    if (activity) {
      out << fmt::format(",{},{},{},{}", r.activity ? r.activity->f107 : 0.0, r.activity ? r.activity->f107a : 0.0,
                         r.activity ? r.activity->ap : 0.0, r.density);
    }
    if (robust && r.robust) {
      const season::SeasonRobust& ro = *r.robust;
      std::string err = ro.error;
      for (char& ch : err) ch = ch == ',' || ch == '"' ? ';' : ch;
      out << (ro.error.empty() ? fmt::format(",{},{},{},{},", ro.found ? "true" : "false", ro.gain,
                                             ro.held ? "true" : "false", ro.worst_pointing_error * deg)
                               : fmt::format(",,,,,{}", err));
    }
    out << "\n";
  }
}

std::string season_text(const season::SeasonAnalysis& a) {
  std::size_t found = 0, stable = 0;
  for (const season::SeasonRecord& r : a.records) {
    found += r.found ? 1 : 0;
    stable += r.found && r.stable ? 1 : 0;
  }
  std::string s = fmt::format("season: {} dates from {} to {}; response found on {}, stable on {}\n", a.records.size(),
                              a.records.front().date.substr(0, 10), a.records.back().date.substr(0, 10), found, stable);
  s += fmt::format("  start: {}\n", a.start);
  if (a.quasi_periodic) {
    s += "  responses: invariant tori (quasi-periodic; verdicts from the normal Lyapunov exponents, max|mu| = exp of "
         "the largest)\n";
  }
  s += "  date        sun-normal[deg]  eclipse  mean[deg]  p-p[deg]  verdict    raise[km/day]\n";
  // Every date would drown the terminal: the first, the last, every event's and about 12 between.
  const std::size_t n = a.records.size();
  const std::size_t stride = std::max<std::size_t>(1, n / 12);
  for (std::size_t i = 0; i < n; ++i) {
    const bool event = std::any_of(a.events.begin(), a.events.end(),
                                   [&](const season::SeasonEvent& e) { return e.index == i || e.index == i + 1; });
    if (!(i == 0 || i + 1 == n || i % stride == 0 || event)) continue;
    const season::SeasonRecord& r = a.records[i];
    if (r.found) {
      s += fmt::format("  {}  {:>15.3f}  {:>7.4f}  {:>9.4f}  {:>8.4f}  {:<9}  {:>12.5f}\n", r.date.substr(0, 10),
                       r.sun_angle_to_orbit_normal * deg, r.eclipse_fraction, r.pointing_error_mean * deg,
                       r.pointing_error_peak_to_peak * deg, equilibria::verdict_label(season::record_verdict(r)),
                       r.raise_rate_km_per_day);
    } else {
      s += fmt::format("  {}  {:>15.3f}  {:>7.4f}  {:>9}  {:>8}  {:<9}  {:>12}\n", r.date.substr(0, 10),
                       r.sun_angle_to_orbit_normal * deg, r.eclipse_fraction, "-", "-", "lost", "-");
    }
  }
  for (const season::SeasonEvent& e : a.events) {
    s += fmt::format("  event {} between {} and {}: {}\n", e.type, e.from_date.substr(0, 10), e.to_date.substr(0, 10),
                     e.detail);
  }
  const season::SeasonWorst w = season::season_worst(a);
  if (w.sun_angle) {
    const season::SeasonRecord& r = a.records[*w.sun_angle];
    s += fmt::format("  worst date (largest sun angle to the orbit normal): {}, {:.3f} deg, eclipse {:.4f}{}\n",
                     r.date.substr(0, 10), r.sun_angle_to_orbit_normal * deg, r.eclipse_fraction,
                     r.found ? fmt::format("; there {}, mean error {:.4f} deg, raise {:.5f} km/day",
                                           equilibria::verdict_label(season::record_verdict(r)),
                                           r.pointing_error_mean * deg, r.raise_rate_km_per_day)
                             : std::string("; no response there"));
  }
  if (w.pointing_error_mean) {
    const season::SeasonRecord& r = a.records[*w.pointing_error_mean];
    s +=
        fmt::format("  worst pointing: {}, mean error {:.4f} deg\n", r.date.substr(0, 10), r.pointing_error_mean * deg);
  }
  if (w.raise_rate) {
    const season::SeasonRecord& r = a.records[*w.raise_rate];
    s += fmt::format("  slowest raising: {}, {:.5f} km/day\n", r.date.substr(0, 10), r.raise_rate_km_per_day);
  }
  if (w.max_multiplier) {
    const season::SeasonRecord& r = a.records[*w.max_multiplier];
    s += fmt::format("  least stable: {}, max|mu| = {:.6f}\n", r.date.substr(0, 10),
                     season::record_max_multiplier_modulus(r));
  }
  // The one line that is not reproducible, last and on its own (scripts drop it).
  s += fmt::format("season computed in {:.2f} s\n", a.seconds);
  return s;
}

}  // namespace sailcone::output
