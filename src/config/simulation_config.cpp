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

#include "field_table.hpp"
#include "sailcone/astro/mission_orbit.hpp"
#include "sailcone/config/config_fields.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"
#include "sailcone/model/cone_clock.hpp"
#include "sailcone/model/orbit_motion.hpp"
#include "sailcone/model/torques.hpp"

namespace sailcone::config {

namespace {

using internal::Field;
using internal::Section;
using nlohmann::json;
constexpr double deg = constants::rad_per_deg;
constexpr double pi = constants::pi;

/// An orientation of the normal given by its cone and clock angles [rad].
struct Orientation {
  std::optional<double> beta;  ///< [rad]
  double phi = 0.0;            ///< [rad]
};

/// The four rows of an orientation inside draft D (member M): beta or beta_deg, phi or phi_deg.
template <class D, Orientation D::*M>
std::vector<Field<D>> orientation_rows(std::string_view beta_meaning, std::string_view beta_default) {
  return {
      {{"beta", FieldKind::number, "rad", {0.0, pi}, {}, beta_default, beta_meaning, "[0, π]"},
       +[](D& d, double v) { (d.*M).beta = v; }},
      {{"beta_deg", FieldKind::number, "deg", {0.0, 180.0}, {}, "", "β in degrees"},
       +[](D& d, double v) { (d.*M).beta = v * deg; }},
      {{"phi", FieldKind::number, "rad", {-2 * pi, 2 * pi}, 0.0, "", "clock angle φ", "[−2π, 2π]"},
       +[](D& d, double v) { (d.*M).phi = v; }},
      {{"phi_deg", FieldKind::number, "deg", {-360.0, 360.0}, {}, "", "φ in degrees"},
       +[](D& d, double v) { (d.*M).phi = v * deg; }},
  };
}

const std::vector<std::pair<std::string_view, std::string_view>> orientation_pairs{{"beta", "beta_deg"},
                                                                                   {"phi", "phi_deg"}};

/// {beta, phi}: an orientation on its own (offset_from, controls.target, metrics.reference).
struct OrientationDraft {
  Orientation o;
};
const Section<OrientationDraft>& orientation_section() {
  static const Section<OrientationDraft> s{
      "orientation",
      orientation_rows<OrientationDraft, &OrientationDraft::o>("cone angle β of n̂ from the orbit normal", "required"),
      orientation_pairs};
  return s;
}

/// An orientation object at `path`, its beta required (`missing` says what else would do).
Orientation read_orientation(const json& v, const std::string& path, std::string_view missing) {
  OrientationDraft d;
  orientation_section().read(v, path, d);
  if (!d.o.beta) fail(path + ".beta", fmt::format("required key is missing {}", missing));
  return d.o;
}

struct InitialDraft {
  Orientation at;
  std::optional<Orientation> offset_from;
  double offset = 0.0;     ///< [rad]
  double direction = 0.0;  ///< [rad]
  std::optional<double> spin_ratio;
  Eigen::Vector3d omega_BL_L = Eigen::Vector3d::Zero();  ///< [rad/s]
};

/// A JSON array of `n` finite numbers, or the failure `what`.
std::vector<double> finite_numbers(const json& v, std::size_t n, const std::string& path, std::string_view what) {
  if (!v.is_array() || v.size() != n) fail(path, fmt::format("must be an array of {}", what));
  std::vector<double> out;
  for (const json& x : v) {
    if (!x.is_number() || !std::isfinite(x.get<double>()))
      fail(path, fmt::format("must be an array of finite {}", what));
    out.push_back(x.get<double>());
  }
  return out;
}

const Section<InitialDraft>& initial_section() {
  static const Section<InitialDraft> s = [] {
    Section<InitialDraft> t{
        "simulation.initial",
        orientation_rows<InitialDraft, &InitialDraft::at>("start cone angle β in L", "required (or offset_from)"),
        orientation_pairs};
    t.fields.push_back({{"spin_ratio",
                         FieldKind::number,
                         "omega_n/omega_o",
                         {-1e6, 1e6},
                         {},
                         "controls.spin_setpoint_ratio",
                         "initial ω_n/ω_o"},
                        +[](InitialDraft& d, double v) { d.spin_ratio = v; }});
    t.fields.push_back({{"omega_BL_L", FieldKind::array, "rad/s", {}, {}, "0", "initial ^Lω_B, L components"},
                        nullptr,
                        +[](InitialDraft& d, const json& v, const std::string& p) {
                          const std::vector<double> w = finite_numbers(v, 3, p, "3 numbers [rad/s]");
                          d.omega_BL_L = Eigen::Vector3d(w[0], w[1], w[2]);
                        }});
    t.fields.push_back({{"offset_from",
                         FieldKind::object,
                         "",
                         {},
                         {},
                         "",
                         "start offset_deg away from this orientation {beta, phi} (e.g. an equilibrium), "
                         "instead of beta"},
                        nullptr,
                        +[](InitialDraft& d, const json& v, const std::string& p) {
                          d.offset_from = read_orientation(v, p, "(or beta_deg)");
                        }});
    t.fields.push_back({{"offset_deg", FieldKind::number, "deg", {0.0, 180.0}, 0.0, "", "the offset's size"},
                        +[](InitialDraft& d, double v) { d.offset = v * deg; }});
    t.fields.push_back({{"offset_direction_deg",
                         FieldKind::number,
                         "deg",
                         {-360.0, 360.0},
                         0.0,
                         "",
                         "its direction in the tangent plane (0 = increasing β, 90 = increasing φ)"},
                        +[](InitialDraft& d, double v) { d.direction = v * deg; }});
    return t;
  }();
  return s;
}

struct ControlsDraft {
  std::optional<double> spin_setpoint_ratio;
  double spin_gain = 0.0;     ///< [N m s]
  double damping_gain = 0.0;  ///< [N m s/rad]
  std::optional<double> kn;   ///< [N m/rad]
  std::optional<double> kp;   ///< [N m]
  std::optional<Orientation> target;
};

const Section<ControlsDraft>& controls_section() {
  static const Section<ControlsDraft> s{
      "simulation.controls",
      {
          {{"spin_setpoint_ratio",
            FieldKind::number,
            "omega_no/omega_o",
            {-1e6, 1e6},
            {},
            "initial.spin_ratio",
            "ω_no/ω_o of the spin control, Eq. (65)"},
           +[](ControlsDraft& d, double v) { d.spin_setpoint_ratio = v; }},
          {{"spin_gain", FieldKind::number, "N m s", {0.0, unbounded}, 0.0, "", "k_s of Eq. (65) (0: off)"},
           +[](ControlsDraft& d, double v) { d.spin_gain = v; }},
          {{"damping_gain", FieldKind::number, "N m s/rad", {0.0, unbounded}, 0.0, "", "k_d of Eq. (66)"},
           +[](ControlsDraft& d, double v) { d.damping_gain = v; }},
          {{"potential_gain", FieldKind::number, "N m/rad", {0.0, unbounded}, {}, "0", "k_n of Eq. (70)"},
           +[](ControlsDraft& d, double v) { d.kn = v; }},
          {{"potential_gain_kp", FieldKind::number, "N m", {0.0, unbounded}, {}, "", "or k_p (k_n = 2 k_p)"},
           +[](ControlsDraft& d, double v) { d.kp = v; }},
          {{"target",
            FieldKind::object,
            "",
            {},
            {},
            "required with a potential gain",
            "n̂_o of the control potential {beta, phi}"},
           nullptr,
           +[](ControlsDraft& d, const json& v, const std::string& p) {
             d.target = read_orientation(v, p, "(or beta_deg); must be in [0, pi] [rad]");
           }},
      },
      {{"potential_gain", "potential_gain_kp"}}};
  return s;
}

const Section<sim::Imperfections>& imperfections_section() {
  static const Section<sim::Imperfections> s{
      "simulation.imperfections",
      {
          {{"spin_setpoint_error",
            FieldKind::number,
            "",
            {-1.0, 10.0},
            0.0,
            "",
            "relative error of the spin setpoint actually used"},
           +[](sim::Imperfections& d, double v) { d.spin_setpoint_error = v; }},
          {{"misalign_rotation_deg",
            FieldKind::number,
            "deg",
            {-180.0, 180.0},
            0.0,
            "",
            "control-torque misalignment: rotation about n̂ (body frame)"},
           +[](sim::Imperfections& d, double v) { d.misalign_rotation = v * deg; }},
          {{"misalign_tilt_deg",
            FieldKind::number,
            "deg",
            {-90.0, 90.0},
            0.0,
            "",
            "control-torque misalignment: tilt off the sail plane"},
           +[](sim::Imperfections& d, double v) { d.misalign_tilt = v * deg; }},
          {{"sun_offset_deg",
            FieldKind::number,
            "deg",
            {0.0, 180.0},
            0.0,
            "",
            "sun angle from the orbit normal (refused with a placed orbit: its sun follows from the epoch)"},
           +[](sim::Imperfections& d, double v) { d.sun_offset = v * deg; }},
      }};
  return s;
}

struct MetricsDraft {
  std::optional<Orientation> reference;
  std::vector<double> tolerances{0.5 * deg, 2.0 * deg, 5.0 * deg};  ///< [rad]
  double last_orbits = 2.0;                                         ///< [orbits]
};

const Section<MetricsDraft>& metrics_section() {
  static const Section<MetricsDraft> s{
      "simulation.metrics",
      {
          {{"reference",
            FieldKind::object,
            "",
            {},
            {},
            "the target, else the end state",
            "the orientation {beta, phi} the pointing errors are measured from"},
           nullptr,
           +[](MetricsDraft& d, const json& v, const std::string& p) {
             d.reference = read_orientation(v, p, "(or beta_deg)");
           }},
          {{"tolerances_deg", FieldKind::array, "deg", {}, {}, "[0.5, 2, 5]", "the settling windows, each in (0, 180)"},
           nullptr,
           +[](MetricsDraft& d, const json& v, const std::string& p) {
             if (!v.is_array() || v.empty()) fail(p, "must be a non-empty array of angles [deg]");
             d.tolerances.clear();
             for (const auto& x : v) {
               if (!x.is_number() || !(x.get<double>() > 0.0) || !(x.get<double>() < 180.0))
                 fail(p, "each must be in (0, 180) [deg]");
               d.tolerances.push_back(x.get<double>() * deg);
             }
           }},
          {{"last_orbits", FieldKind::number, "orbits", {1e-3, 1e4}, 2.0, "", "the steady-state window"},
           +[](MetricsDraft& d, double v) { d.last_orbits = v; }},
      }};
  return s;
}

/// The simulation key a Monte Carlo key draws for, whose range every draw must respect.
const FieldDoc& drawn_key(std::string_view key) {
  if (key == "initial_beta_deg") return orientation_section().row("beta_deg");
  if (key == "initial_phi_deg") return orientation_section().row("phi_deg");
  return imperfections_section().row(key);
}

/// One distribution {uniform [a, b] | normal [mean, sd] | fixed x} for `key`, in its unit.
sim::Distribution read_distribution(const json& v, const std::string& kp, std::string_view key) {
  check_object_keys(v, kp, {"uniform", "normal", "fixed"});
  if (v.size() != 1) fail(kp, "give exactly one of uniform [a, b], normal [mean, sd], fixed x");
  sim::Distribution d;
  double a_in = 0.0, b_in = 0.0;  // as written, in the key's unit
  const bool angle_key = key.size() > 4 && key.substr(key.size() - 4) == "_deg";
  const double scale = angle_key ? deg : 1.0;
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
  // Every value drawn must be one the key itself accepts: the support of a uniform or fixed
  // distribution lies within the key's range, and a normal one has its mean inside and is
  // truncated to the range (redrawn; the document says so).
  const double lo = drawn_key(key).range.lo, hi = drawn_key(key).range.hi;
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
      fail(kp + ".normal",
           fmt::format("standard deviation must be at most the width of {}'s range ({}), got {}", key, hi - lo, b_in));
    }
    d.lower = lo * scale;
    d.upper = hi * scale;
  }
  return d;
}

/// The row of a distributed key: draft member M, drawn like simulation key `key`.
template <std::optional<sim::Distribution> sim::MonteCarloSpec::*M>
Field<sim::MonteCarloSpec> distribution_row(std::string_view key, std::string_view meaning) {
  return {{key, FieldKind::object, "", {}, {}, "fixed at the simulation's value", meaning},
          nullptr,
          +[](sim::MonteCarloSpec& d, const json& v, const std::string& p) {
            const std::string_view k = std::string_view(p).substr(p.rfind('.') + 1);
            d.*M = read_distribution(v, p, k);
          }};
}

const Section<sim::MonteCarloSpec>& distributions_section() {
  static const Section<sim::MonteCarloSpec> s{
      "simulation.monte_carlo.distributions",
      {
          distribution_row<&sim::MonteCarloSpec::initial_beta>("initial_beta_deg", "the start cone angle [deg]"),
          distribution_row<&sim::MonteCarloSpec::initial_phi>("initial_phi_deg", "the start clock angle [deg]"),
          distribution_row<&sim::MonteCarloSpec::spin_setpoint_error>("spin_setpoint_error",
                                                                      "imperfections.spin_setpoint_error"),
          distribution_row<&sim::MonteCarloSpec::misalign_rotation>("misalign_rotation_deg",
                                                                    "imperfections.misalign_rotation_deg"),
          distribution_row<&sim::MonteCarloSpec::misalign_tilt>("misalign_tilt_deg", "imperfections.misalign_tilt_deg"),
          distribution_row<&sim::MonteCarloSpec::sun_offset>("sun_offset_deg", "imperfections.sun_offset_deg"),
      }};
  return s;
}

const Section<sim::MonteCarloSpec>& monte_carlo_section() {
  static const Section<sim::MonteCarloSpec> s{
      "simulation.monte_carlo",
      {
          {{"runs", FieldKind::integer, "", {1.0, 1e6}, 100.0, "", "the number of runs"},
           +[](sim::MonteCarloSpec& d, double v) { d.runs = static_cast<std::size_t>(v); }},
          {{"seed", FieldKind::number, "", {0.0, 9e15}, 1.0, "", "the random seed (the same seed, the same runs)"},
           +[](sim::MonteCarloSpec& d, double v) { d.seed = static_cast<std::uint64_t>(v); }},
          {{"target_tolerance_deg",
            FieldKind::number,
            "deg",
            {1e-6, 180.0},
            5.0,
            "",
            "a run reached the target when its final error is below this"},
           +[](sim::MonteCarloSpec& d, double v) { d.target_tolerance = v * deg; }},
          {{"distributions",
            FieldKind::object,
            "",
            {},
            {},
            "every key fixed",
            "each drawn key: {\"uniform\": [a, b]}, {\"normal\": [mean, sd]} (truncated to the key's range) or "
            "{\"fixed\": x}"},
           nullptr,
           +[](sim::MonteCarloSpec& d, const json& v, const std::string& p) { distributions_section().read(v, p, d); }},
      }};
  return s;
}

struct SimulationDraft {
  InitialDraft initial;
  ControlsDraft controls;
  sim::Imperfections imperfections;
  std::optional<Eigen::Matrix3d> inertia_C;  ///< [kg m^2]
  sim::IntegrationOptions integration;
  MetricsDraft metrics;
  std::optional<sim::MonteCarloSpec> monte_carlo;
};

const Section<SimulationDraft>& simulation_section() {
  static const Section<SimulationDraft> s{
      "simulation",
      {
          {{"initial", FieldKind::object, "", {}, {}, "required (its beta)", "the start attitude and rates"},
           nullptr,
           +[](SimulationDraft& d, const json& v, const std::string& p) { initial_section().read(v, p, d.initial); },
           true},
          {{"controls", FieldKind::object, "", {}, {}, "every control off", "the control laws, Eqs. (65), (66), (70)"},
           nullptr,
           +[](SimulationDraft& d, const json& v, const std::string& p) { controls_section().read(v, p, d.controls); },
           true},
          {{"imperfections", FieldKind::object, "", {}, {}, "none", "the setpoint error, the misalignment, the sun"},
           nullptr,
           +[](SimulationDraft& d, const json& v, const std::string& p) {
             imperfections_section().read(v, p, d.imperfections);
           },
           true},
          {{"inertia_tensor",
            FieldKind::array,
            "kg m^2",
            {},
            {},
            "diag(I_T, I_T, I_n)",
            "3×3 in C, symmetric, positive definite, with the triangle inequality"},
           nullptr,
           +[](SimulationDraft& d, const json& v, const std::string& p) {
             Eigen::Matrix3d m;
             if (!v.is_array() || v.size() != 3) fail(p, "must be a 3x3 array [kg m^2]");
             for (int r = 0; r < 3; ++r) {
               const json& row = v[static_cast<std::size_t>(r)];
               if (!row.is_array() || row.size() != 3) fail(p, "must be a 3x3 array [kg m^2]");
               for (int c = 0; c < 3; ++c) {
                 const json& x = row[static_cast<std::size_t>(c)];
                 if (!x.is_number() || !std::isfinite(x.get<double>()))
                   fail(fmt::format("{}[{}][{}]", p, r, c), "must be a finite number [kg m^2]");
                 m(r, c) = x.get<double>();
               }
             }
             sim::check_inertia(m, p);
             d.inertia_C = m;
           }},
          {{"duration_orbits", FieldKind::number, "orbits", {1e-6, 1e4}, 10.0, "", "the simulated time"},
           +[](SimulationDraft& d, double v) { d.integration.duration_orbits = v; }},
          {{"samples_per_orbit",
            FieldKind::number,
            "1/orbit",
            {1.0, 1e5},
            100.0,
            "",
            "the output grid (duration_orbits × samples_per_orbit ≤ 2e7)"},
           +[](SimulationDraft& d, double v) { d.integration.samples_per_orbit = v; }},
          {{"relative_tolerance",
            FieldKind::number,
            "",
            {1e-14, 1e-3},
            1e-10,
            "",
            "the integrator's, rates scaled by ω_o"},
           +[](SimulationDraft& d, double v) { d.integration.relative_tolerance = v; }},
          {{"absolute_tolerance",
            FieldKind::number,
            "",
            {1e-16, 1e-3},
            1e-12,
            "",
            "the integrator's, rates scaled by ω_o"},
           +[](SimulationDraft& d, double v) { d.integration.absolute_tolerance = v; }},
          {{"max_rhs_evaluations",
            FieldKind::number,
            "",
            {1e3, 1e13},
            sim::IntegrationOptions{}.max_rhs_evaluations,
            "",
            "the bound on the work of simulate, periodic, continue and season (right-hand sides): a run estimated "
            "over it is refused before it starts (exit 2), and stopped at 4 times it (exit 1); see commands.md, "
            "Long runs"},
           +[](SimulationDraft& d, double v) { d.integration.max_rhs_evaluations = v; }},
          {{"metrics", FieldKind::object, "", {}, {}, "the defaults of its keys", "how the run is measured"},
           nullptr,
           +[](SimulationDraft& d, const json& v, const std::string& p) { metrics_section().read(v, p, d.metrics); },
           true},
          {{"monte_carlo", FieldKind::object, "", {}, {}, "none", "runs drawn from distributions (--monte-carlo)"},
           nullptr,
           +[](SimulationDraft& d, const json& v, const std::string& p) {
             sim::MonteCarloSpec mc;
             monte_carlo_section().read(v, p, mc);
             d.monte_carlo = mc;
           }},
      }};
  return s;
}

}  // namespace

std::vector<SectionDoc> simulation_sections() {
  return {simulation_section().doc(),  initial_section().doc(),       orientation_section().doc(),
          controls_section().doc(),    imperfections_section().doc(), metrics_section().doc(),
          monte_carlo_section().doc(), distributions_section().doc()};
}

SimulationSpec parse_simulation(const json& j, const std::string& origin) {
  const CaseAndSection parts = split_case_and_section(j, "simulation", origin);
  SimulationSpec spec{};
  spec.c = parse_case(parts.case_part, origin);
  SimulationDraft d;
  simulation_section().read(parts.section, "simulation", d);
  const json& s = parts.section;
  const auto& k = spec.c.coefficients;
  sim::Plant& p = spec.plant;
  p.coefficients = k;
  p.inertia_C = d.inertia_C.value_or(sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse));

  // Initial attitude and rates.
  const InitialDraft& ini = d.initial;
  if (ini.offset_from) {
    // An offset from an orientation (e.g. an equilibrium): `offset_deg` along the direction
    // `offset_direction_deg` in its tangent plane (0 = increasing beta, 90 = increasing phi).
    if (ini.at.beta) fail("simulation.initial", "give beta or offset_from, not both");
    const Eigen::Vector3d n =
        model::offset_normal(*ini.offset_from->beta, ini.offset_from->phi, ini.offset, ini.direction);
    std::tie(spec.initial_beta, spec.initial_phi) = model::cone_and_clock(n);
  } else {
    if (!ini.at.beta)
      fail("simulation.initial.beta",
           "required key is missing (or beta_deg, or offset_from); must be in [0, pi] [rad]");
    spec.initial_beta = *ini.at.beta;
    spec.initial_phi = ini.at.phi;
  }

  // Controls.
  const ControlsDraft& ctl = d.controls;
  spec.initial_spin_ratio = ini.spin_ratio.value_or(ctl.spin_setpoint_ratio.value_or(0.0));
  p.controls.spin_setpoint = ctl.spin_setpoint_ratio.value_or(spec.initial_spin_ratio) * k.orbit_rate;
  p.controls.spin_gain = ctl.spin_gain;
  p.controls.damping_gain = ctl.damping_gain;
  p.controls.potential_gain = ctl.kn ? *ctl.kn : (ctl.kp ? control::kn_from_kp(*ctl.kp) : 0.0);
  if (ctl.target) p.controls.target_L = model::normal_from_angles(*ctl.target->beta, ctl.target->phi);
  if (p.controls.potential_gain > 0.0 && !ctl.target)
    fail("simulation.controls.target", "required with a potential gain");

  // Imperfections.
  p.imperfections = d.imperfections;
  const json empty = json::object();
  const json& imp = s.contains("imperfections") ? s["imperfections"] : empty;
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
  spec.integration = d.integration;
  if (spec.integration.duration_orbits * spec.integration.samples_per_orbit > 2e7) {
    fail("simulation.samples_per_orbit", "duration_orbits * samples_per_orbit must be <= 2e7 samples");
  }
  spec.reference_given = ctl.target.has_value();
  spec.metrics.reference_L = p.controls.target_L;
  if (d.metrics.reference) {
    spec.metrics.reference_L = model::normal_from_angles(*d.metrics.reference->beta, d.metrics.reference->phi);
    spec.reference_given = true;
  }
  spec.metrics.tolerances = d.metrics.tolerances;
  spec.metrics.last_orbits = d.metrics.last_orbits;
  spec.initial = sim::initial_state(p, spec.initial_beta, spec.initial_phi, ini.omega_BL_L,
                                    spec.initial_spin_ratio * k.orbit_rate);
  spec.initial_omega_BL_L = ini.omega_BL_L;
  spec.monte_carlo = d.monte_carlo;
  return spec;
}

SimulationSpec load_simulation_file(const std::string& path) {
  return parse_simulation(read_json_file(path, "file"), path);
}

}  // namespace sailcone::config
