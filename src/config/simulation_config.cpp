#include "sailcone/config/simulation_config.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <tuple>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "sailcone/astro/mission_orbit.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/model/cone_clock.hpp"
#include "sailcone/model/orbit_motion.hpp"
#include "sailcone/model/torques.hpp"

namespace sailcone::config {

namespace {

using nlohmann::json;

std::optional<double> sim_number(const json& obj, const std::string& path, const std::string& key, double lo, double hi,
                                 std::string_view unit) {
  const auto it = obj.find(key);
  if (it == obj.end()) return std::nullopt;
  const std::string full = path + "." + key;
  if (!it->is_number()) fail(full, fmt::format("must be a number [{}], got {}", unit, it->dump()));
  const double v = it->get<double>();
  if (!std::isfinite(v) || v < lo || v > hi)
    fail(full, fmt::format("must be in [{}, {}] [{}], got {}", lo, hi, unit, v));
  return v;
}

/// An angle given in radians under `key` or in degrees under `key_deg`, not both.
std::optional<double> angle(const json& obj, const std::string& path, const std::string& key, double lo, double hi) {
  const auto r = sim_number(obj, path, key, lo, hi, "rad");
  const auto d = sim_number(obj, path, key + "_deg", lo / constants::rad_per_deg, hi / constants::rad_per_deg, "deg");
  if (r && d) fail(path, fmt::format("give {} or {}_deg, not both", key, key));
  if (d) return *d * constants::rad_per_deg;
  return r;
}

/// The range each Monte Carlo key's own simulation key accepts (in the key's unit).
std::pair<double, double> distribution_range(const std::string& key) {
  if (key == "initial_beta_deg") return {0.0, 180.0};
  if (key == "initial_phi_deg") return {-360.0, 360.0};
  if (key == "spin_setpoint_error") return {-1.0, 10.0};
  if (key == "misalign_rotation_deg") return {-180.0, 180.0};
  if (key == "misalign_tilt_deg") return {-90.0, 90.0};
  return {0.0, 180.0};  // sun_offset_deg
}

}  // namespace

SimulationSpec parse_simulation(const json& j, const std::string& origin) {
  const CaseAndSection parts = split_case_and_section(j, "simulation", origin);
  SimulationSpec spec{};
  spec.c = parse_case(parts.case_part, origin);
  const json& s = parts.section;
  check_object_keys(s, "simulation",
                    {"initial", "controls", "imperfections", "inertia_tensor", "duration_orbits", "samples_per_orbit",
                     "relative_tolerance", "absolute_tolerance", "max_rhs_evaluations", "metrics", "monte_carlo"});
  const auto& k = spec.c.coefficients;
  sim::Plant& p = spec.plant;
  p.coefficients = k;
  p.inertia_C = sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse);
  if (const auto it = s.find("inertia_tensor"); it != s.end()) {
    Eigen::Matrix3d m;
    if (!it->is_array() || it->size() != 3) fail("simulation.inertia_tensor", "must be a 3x3 array [kg m^2]");
    for (int r = 0; r < 3; ++r) {
      const json& row = (*it)[static_cast<std::size_t>(r)];
      if (!row.is_array() || row.size() != 3) fail("simulation.inertia_tensor", "must be a 3x3 array [kg m^2]");
      for (int c = 0; c < 3; ++c) {
        const json& v = row[static_cast<std::size_t>(c)];
        if (!v.is_number() || !std::isfinite(v.get<double>()))
          fail(fmt::format("simulation.inertia_tensor[{}][{}]", r, c), "must be a finite number [kg m^2]");
        m(r, c) = v.get<double>();
      }
    }
    sim::check_inertia(m, "simulation.inertia_tensor");
    p.inertia_C = m;
  }

  // Initial attitude and rates.
  const json empty = json::object();
  const json& ini = s.contains("initial") ? s["initial"] : empty;
  check_object_keys(ini, "simulation.initial",
                    {"beta", "beta_deg", "phi", "phi_deg", "spin_ratio", "omega_BL_L", "offset_from", "offset_deg",
                     "offset_direction_deg"});
  if (const auto of = ini.find("offset_from"); of != ini.end()) {
    // An offset from an orientation (e.g. an equilibrium): `offset_deg` along the direction
    // `offset_direction_deg` in its tangent plane (0 = increasing beta, 90 = increasing phi).
    if (ini.contains("beta") || ini.contains("beta_deg"))
      fail("simulation.initial", "give beta or offset_from, not both");
    check_object_keys(*of, "simulation.initial.offset_from", {"beta", "beta_deg", "phi", "phi_deg"});
    const auto ob = angle(*of, "simulation.initial.offset_from", "beta", 0.0, constants::pi);
    if (!ob) fail("simulation.initial.offset_from.beta", "required key is missing (or beta_deg)");
    const double op =
        angle(*of, "simulation.initial.offset_from", "phi", -2 * constants::pi, 2 * constants::pi).value_or(0.0);
    const double off =
        sim_number(ini, "simulation.initial", "offset_deg", 0.0, 180.0, "deg").value_or(0.0) * constants::rad_per_deg;
    const double dir =
        sim_number(ini, "simulation.initial", "offset_direction_deg", -360.0, 360.0, "deg").value_or(0.0) *
        constants::rad_per_deg;
    const Eigen::Vector3d n = model::offset_normal(*ob, op, off, dir);
    std::tie(spec.initial_beta, spec.initial_phi) = model::cone_and_clock(n);
  } else {
    const auto beta0 = angle(ini, "simulation.initial", "beta", 0.0, constants::pi);
    if (!beta0)
      fail("simulation.initial.beta",
           "required key is missing (or beta_deg, or offset_from); must be in [0, pi] [rad]");
    spec.initial_beta = *beta0;
    spec.initial_phi = angle(ini, "simulation.initial", "phi", -2 * constants::pi, 2 * constants::pi).value_or(0.0);
  }
  const auto spin = sim_number(ini, "simulation.initial", "spin_ratio", -1e6, 1e6, "omega_n/omega_o");
  Eigen::Vector3d w_bl = Eigen::Vector3d::Zero();
  if (const auto it = ini.find("omega_BL_L"); it != ini.end()) {
    if (!it->is_array() || it->size() != 3)
      fail("simulation.initial.omega_BL_L", "must be an array of 3 numbers [rad/s]");
    for (int i = 0; i < 3; ++i) {
      const json& v = (*it)[static_cast<std::size_t>(i)];
      if (!v.is_number() || !std::isfinite(v.get<double>()))
        fail("simulation.initial.omega_BL_L", "must be an array of 3 finite numbers [rad/s]");
      w_bl[i] = v.get<double>();
    }
  }

  // Controls.
  const json& ctl = s.contains("controls") ? s["controls"] : empty;
  check_object_keys(
      ctl, "simulation.controls",
      {"spin_setpoint_ratio", "spin_gain", "damping_gain", "potential_gain", "potential_gain_kp", "target"});
  const auto setpoint = sim_number(ctl, "simulation.controls", "spin_setpoint_ratio", -1e6, 1e6, "omega_no/omega_o");
  spec.initial_spin_ratio = spin.value_or(setpoint.value_or(0.0));
  p.controls.spin_setpoint = setpoint.value_or(spec.initial_spin_ratio) * k.orbit_rate;
  p.controls.spin_gain = sim_number(ctl, "simulation.controls", "spin_gain", 0.0, unbounded, "N m s").value_or(0.0);
  p.controls.damping_gain =
      sim_number(ctl, "simulation.controls", "damping_gain", 0.0, unbounded, "N m s/rad").value_or(0.0);
  const auto kn = sim_number(ctl, "simulation.controls", "potential_gain", 0.0, unbounded, "N m/rad");
  const auto kp = sim_number(ctl, "simulation.controls", "potential_gain_kp", 0.0, unbounded, "N m");
  if (kn && kp)
    fail("simulation.controls", "give potential_gain (k_n [N m/rad]) or potential_gain_kp (k_p [N m]), not both");
  p.controls.potential_gain = kn ? *kn : (kp ? control::kn_from_kp(*kp) : 0.0);
  bool target_given = false;
  if (const auto it = ctl.find("target"); it != ctl.end()) {
    check_object_keys(*it, "simulation.controls.target", {"beta", "beta_deg", "phi", "phi_deg"});
    const auto tb = angle(*it, "simulation.controls.target", "beta", 0.0, constants::pi);
    if (!tb) fail("simulation.controls.target.beta", "required key is missing (or beta_deg); must be in [0, pi] [rad]");
    const double tp =
        angle(*it, "simulation.controls.target", "phi", -2 * constants::pi, 2 * constants::pi).value_or(0.0);
    p.controls.target_L = model::normal_from_angles(*tb, tp);
    target_given = true;
  }
  if (p.controls.potential_gain > 0.0 && !target_given)
    fail("simulation.controls.target", "required with a potential gain");

  // Imperfections.
  const json& imp = s.contains("imperfections") ? s["imperfections"] : empty;
  check_object_keys(imp, "simulation.imperfections",
                    {"spin_setpoint_error", "misalign_rotation_deg", "misalign_tilt_deg", "sun_offset_deg"});
  p.imperfections.spin_setpoint_error =
      sim_number(imp, "simulation.imperfections", "spin_setpoint_error", -1.0, 10.0, "-").value_or(0.0);
  p.imperfections.misalign_rotation =
      sim_number(imp, "simulation.imperfections", "misalign_rotation_deg", -180.0, 180.0, "deg").value_or(0.0) *
      constants::rad_per_deg;
  p.imperfections.misalign_tilt =
      sim_number(imp, "simulation.imperfections", "misalign_tilt_deg", -90.0, 90.0, "deg").value_or(0.0) *
      constants::rad_per_deg;
  p.imperfections.sun_offset =
      sim_number(imp, "simulation.imperfections", "sun_offset_deg", 0.0, 180.0, "deg").value_or(0.0) *
      constants::rad_per_deg;
  if (spec.c.sun != model::SunDirection::orbit_normal && p.imperfections.sun_offset == 0.0) {
    p.imperfections.sun_offset = constants::pi;  // sun_direction anti_orbit_normal
  }
  if (spec.c.design) {
    p.orbit = model::orbit_motion(*spec.c.design);
    if (spec.c.design->orbit.placement) {
      // A placed orbit's sun follows from its epoch (frozen there over the simulation).
      if (imp.contains("sun_offset_deg")) {
        fail("simulation.imperfections.sun_offset_deg",
             fmt::format("the orbit is placed among the seasons (orbit.epoch {}), so the sun's angle to its normal "
                         "follows from the date; remove sun_offset_deg or the orbit's placement",
                         spec.c.design->orbit.placement->epoch));
      }
      if (spec.c.sun != model::SunDirection::orbit_normal) {
        fail("sun_direction", "the orbit is placed among the seasons (orbit.epoch), so the sun follows from the date");
      }
      const astro::MissionOrbit mo = astro::mission_orbit(spec.c.design->orbit);
      p.imperfections.sun_offset = model::place_sun(p.orbit, astro::season_geometry(mo, mo.epoch_jd, "orbit.epoch"));
    }
  }

  // Integration and metrics.
  spec.integration.duration_orbits = sim_number(s, "simulation", "duration_orbits", 1e-6, 1e4, "orbits").value_or(10.0);
  spec.integration.samples_per_orbit =
      sim_number(s, "simulation", "samples_per_orbit", 1.0, 1e5, "1/orbit").value_or(100.0);
  spec.integration.relative_tolerance =
      sim_number(s, "simulation", "relative_tolerance", 1e-14, 1e-3, "-").value_or(1e-10);
  spec.integration.absolute_tolerance =
      sim_number(s, "simulation", "absolute_tolerance", 1e-16, 1e-3, "-").value_or(1e-12);
  spec.integration.max_rhs_evaluations =
      sim_number(s, "simulation", "max_rhs_evaluations", 1e3, 1e13, "-").value_or(spec.integration.max_rhs_evaluations);
  if (spec.integration.duration_orbits * spec.integration.samples_per_orbit > 2e7) {
    fail("simulation.samples_per_orbit", "duration_orbits * samples_per_orbit must be <= 2e7 samples");
  }
  const json& met = s.contains("metrics") ? s["metrics"] : empty;
  check_object_keys(met, "simulation.metrics", {"reference", "tolerances_deg", "last_orbits"});
  spec.reference_given = target_given;
  spec.metrics.reference_L = p.controls.target_L;
  if (const auto it = met.find("reference"); it != met.end()) {
    check_object_keys(*it, "simulation.metrics.reference", {"beta", "beta_deg", "phi", "phi_deg"});
    const auto rb = angle(*it, "simulation.metrics.reference", "beta", 0.0, constants::pi);
    if (!rb) fail("simulation.metrics.reference.beta", "required key is missing (or beta_deg)");
    spec.metrics.reference_L = model::normal_from_angles(
        *rb, angle(*it, "simulation.metrics.reference", "phi", -2 * constants::pi, 2 * constants::pi).value_or(0.0));
    spec.reference_given = true;
  }
  if (const auto it = met.find("tolerances_deg"); it != met.end()) {
    if (!it->is_array() || it->empty())
      fail("simulation.metrics.tolerances_deg", "must be a non-empty array of angles [deg]");
    spec.metrics.tolerances.clear();
    for (const auto& v : *it) {
      if (!v.is_number() || !(v.get<double>() > 0.0) || !(v.get<double>() < 180.0))
        fail("simulation.metrics.tolerances_deg", "each must be in (0, 180) [deg]");
      spec.metrics.tolerances.push_back(v.get<double>() * constants::rad_per_deg);
    }
  } else {
    spec.metrics.tolerances = {0.5 * constants::rad_per_deg, 2.0 * constants::rad_per_deg,
                               5.0 * constants::rad_per_deg};
  }
  spec.metrics.last_orbits = sim_number(met, "simulation.metrics", "last_orbits", 1e-3, 1e4, "orbits").value_or(2.0);
  spec.initial =
      sim::initial_state(p, spec.initial_beta, spec.initial_phi, w_bl, spec.initial_spin_ratio * k.orbit_rate);
  spec.initial_omega_BL_L = w_bl;
  if (const auto it = s.find("monte_carlo"); it != s.end()) {
    const std::string mp = "simulation.monte_carlo";
    check_object_keys(*it, mp, {"runs", "seed", "target_tolerance_deg", "distributions"});
    sim::MonteCarloSpec mc;
    mc.runs = static_cast<std::size_t>(sim_number(*it, mp, "runs", 1, 1e6, "-").value_or(100));
    if (static_cast<double>(mc.runs) != sim_number(*it, mp, "runs", 1, 1e6, "-").value_or(100))
      fail(mp + ".runs", "must be a whole number");
    mc.seed = static_cast<std::uint64_t>(sim_number(*it, mp, "seed", 0, 9e15, "-").value_or(1));
    mc.target_tolerance =
        sim_number(*it, mp, "target_tolerance_deg", 1e-6, 180.0, "deg").value_or(5.0) * constants::rad_per_deg;
    if (const auto dt = it->find("distributions"); dt != it->end()) {
      const std::string dp = mp + ".distributions";
      check_object_keys(*dt, dp,
                        {"initial_beta_deg", "initial_phi_deg", "spin_setpoint_error", "misalign_rotation_deg",
                         "misalign_tilt_deg", "sun_offset_deg"});
      for (const auto& [key, v] : dt->items()) {
        const std::string kp = dp + "." + key;
        check_object_keys(v, kp, {"uniform", "normal", "fixed"});
        if (v.size() != 1) fail(kp, "give exactly one of uniform [a, b], normal [mean, sd], fixed x");
        sim::Distribution d;
        double a_in = 0.0, b_in = 0.0;  // as written, in the key's unit
        const bool angle_key = key.size() > 4 && key.substr(key.size() - 4) == "_deg";
        const double scale = angle_key ? constants::rad_per_deg : 1.0;
        if (v.contains("fixed")) {
          if (!v["fixed"].is_number() || !std::isfinite(v["fixed"].get<double>()))
            fail(kp + ".fixed", "must be a finite number");
          a_in = v["fixed"].get<double>();
          d = {sim::DistributionKind::fixed, a_in * scale, 0.0};
        } else {
          const bool uni = v.contains("uniform");
          const json& arr = uni ? v["uniform"] : v["normal"];
          const std::string ap = kp + (uni ? ".uniform" : ".normal");
          if (!arr.is_array() || arr.size() != 2 || !arr[0].is_number() || !arr[1].is_number() ||
              !std::isfinite(arr[0].get<double>()) || !std::isfinite(arr[1].get<double>())) {
            fail(ap, "must be an array of two finite numbers");
          }
          const double a = arr[0].get<double>(), b = arr[1].get<double>();
          if (uni && !(a <= b)) fail(ap, fmt::format("must have lower <= upper, got [{}, {}]", a, b));
          if (!uni && !(b >= 0.0)) fail(ap, fmt::format("standard deviation must be >= 0, got {}", b));
          a_in = a;
          b_in = b;
          d = {uni ? sim::DistributionKind::uniform : sim::DistributionKind::normal, a * scale, b * scale};
        }
        // Every value drawn must be one the key itself accepts: the support of a uniform or
        // fixed distribution lies within the key's range, and a normal one has its mean inside
        // and is truncated to the range (redrawn; the document says so).
        const auto [lo, hi] = distribution_range(key);
        if (d.kind == sim::DistributionKind::fixed && !(a_in >= lo && a_in <= hi)) {
          fail(kp + ".fixed", fmt::format("must be in [{}, {}] like {}, got {}", lo, hi, key, a_in));
        }
        if (d.kind == sim::DistributionKind::uniform && !(a_in >= lo && b_in <= hi)) {
          fail(kp + ".uniform", fmt::format("must lie within [{}, {}] like {}, got [{}, {}]", lo, hi, key, a_in, b_in));
        }
        if (d.kind == sim::DistributionKind::normal) {
          if (!(a_in >= lo && a_in <= hi)) {
            fail(kp + ".normal", fmt::format("mean must be in [{}, {}] like {}, got {}", lo, hi, key, a_in));
          }
          if (!(b_in <= hi - lo)) {
            fail(kp + ".normal", fmt::format("standard deviation must be at most the width of {}'s range ({}), got {}",
                                             key, hi - lo, b_in));
          }
          d.lower = lo * scale;
          d.upper = hi * scale;
        }
        if (key == "initial_beta_deg")
          mc.initial_beta = d;
        else if (key == "initial_phi_deg")
          mc.initial_phi = d;
        else if (key == "spin_setpoint_error")
          mc.spin_setpoint_error = d;
        else if (key == "misalign_rotation_deg")
          mc.misalign_rotation = d;
        else if (key == "misalign_tilt_deg")
          mc.misalign_tilt = d;
        else
          mc.sun_offset = d;
      }
    }
    spec.monte_carlo = mc;
  }
  return spec;
}

SimulationSpec load_simulation_file(const std::string& path) {
  return parse_simulation(read_json_file(path, "file"), path);
}

}  // namespace sailcone::config
