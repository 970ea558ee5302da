#include "sailcone/config/uncertainty_config.hpp"

#include "sailcone/config/json_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "field_table.hpp"
#include "sailcone/config/case_config.hpp"
#include "sailcone/config/config_fields.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/model/coefficients.hpp"

namespace sailcone::config {

namespace {

using nlohmann::json;

[[noreturn]] void fail_at(const std::string& path, const std::string& msg) {
  throw input_error(fmt::format("uncertainty.{}: {}", path, msg));
}

double finite_number(const json& obj, const std::string& key, const std::string& path) {
  const auto it = obj.find(key);
  if (it == obj.end()) fail_at(path + "." + key, "required key is missing");
  if (!it->is_number()) {
    fail_at(path + "." + key, fmt::format("must be a number, got {} {}", json_type_name(*it), it->dump()));
  }
  const double v = it->get<double>();
  if (!std::isfinite(v)) fail_at(path + "." + key, fmt::format("must be finite, got {}", v));
  return v;
}

}  // namespace

namespace {

using internal::Section;

/// No draft: these rows are read by position (the slot of each uncertain quantity).
struct NoDraft {};

/// An interval of one uncertain quantity, as a section of its own (the reference table).
const Section<NoDraft>& interval_section() {
  static const Section<NoDraft> s{
      "uncertainty.interval",
      {
          {{"relative", FieldKind::number, "", {0.0, 1.0, true, false}, {}, "", "nominal × (1 ± relative); alone"}},
          {{"min", FieldKind::number, "the key's", {}, {}, "", "the lower bound (with max)"}},
          {{"max", FieldKind::number, "the key's", {}, {}, "", "the upper bound (with min)"}},
          {{"min_ratio", FieldKind::number, "omega_no/omega_o", {}, {}, "", "spin only: the lower bound in ω_no/ω_o"}},
          {{"max_ratio", FieldKind::number, "omega_no/omega_o", {}, {}, "", "spin only: the upper bound"}},
      }};
  return s;
}

/// The coefficient keys (the order of control::uncertain_parameter_names), then the physical
/// sections.
const Section<NoDraft>& box_section() {
  static const Section<NoDraft> s{
      "uncertainty",
      {
          {{"tau_am", FieldKind::object, "N m", {0.0, unbounded}, {}, "exact", "τ_am, Eq. (21)"}},
          {{"tau_sm", FieldKind::object, "N m", {0.0, unbounded}, {}, "exact", "τ_sm, Eq. (22)"}},
          {{"inertia_normal", FieldKind::object, "kg m^2", {0.0, unbounded, false}, {}, "exact", "I_n"}},
          {{"inertia_transverse", FieldKind::object, "kg m^2", {0.0, unbounded, false}, {}, "exact", "I_T"}},
          {{"orbit_rate", FieldKind::object, "rad/s", {0.0, unbounded, false}, {}, "exact", "ω_o"}},
          {{"spin",
            FieldKind::object,
            "rad/s",
            {},
            {},
            "exact",
            "the true spin (the commanded one stays nominal); or min_ratio/max_ratio in ω_no/ω_o"}},
          {{"sailcraft",
            FieldKind::object,
            "",
            {},
            {},
            "exact",
            "physical keys of the sail (uncertainty.sailcraft); needs the case's physical form"}},
          {{"environment",
            FieldKind::object,
            "",
            {},
            {},
            "exact",
            "physical keys of the environment (uncertainty.environment)"}},
      }};
  return s;
}

/// The coefficient keys of `j`; with `physical_too` the keys "sailcraft" and "environment" are
/// left for the physical parser.
control::ParameterBox parse_coefficient_keys(const json& j, const std::array<double, 6>& nominal, bool physical_too,
                                             bool check_nominal = true) {
  if (!j.is_object()) throw input_error(fmt::format("uncertainty: must be a JSON object, got {}", json_type_name(j)));
  check_object_keys(j, "uncertainty", box_section().keys());
  const std::vector<std::string_view> names(control::uncertain_parameter_names.begin(),
                                            control::uncertain_parameter_names.end());
  control::ParameterBox box{nominal, nominal, nominal};
  for (const auto& [key, value] : j.items()) {
    if (key == "sailcraft" || key == "environment") {
      if (physical_too) continue;
      throw input_error(fmt::format("uncertainty.{}: a physical key needs the case (use parse_uncertainty_box)", key));
    }
    const auto pos = std::find(names.begin(), names.end(), key);
    const auto i = static_cast<std::size_t>(pos - names.begin());
    if (!value.is_object()) fail_at(key, "must be an object with \"relative\", or \"min\" and \"max\"");
    const std::string unit = control::uncertain_parameter_units[i];
    const bool spin = key == "spin";
    const double orbit_rate = nominal[4];
    std::vector<std::string_view> sub = interval_section().keys();
    if (!spin) sub.resize(3);  // relative, min, max
    check_object_keys(value, "uncertainty." + key, sub);
    if (value.contains("relative")) {
      if (value.size() != 1) fail_at(key, "give either \"relative\" or absolute bounds, not both");
      const double r = finite_number(value, "relative", key);
      if (!(r >= 0.0 && r < 1.0)) fail_at(key + ".relative", fmt::format("must be in [0, 1), got {}", r));
      const double a = nominal[i] * (1.0 - r), b = nominal[i] * (1.0 + r);
      box.lower[i] = std::min(a, b);
      box.upper[i] = std::max(a, b);
    } else if (spin && (value.contains("min_ratio") || value.contains("max_ratio"))) {
      box.lower[i] = finite_number(value, "min_ratio", key) * orbit_rate;
      box.upper[i] = finite_number(value, "max_ratio", key) * orbit_rate;
    } else {
      box.lower[i] = finite_number(value, "min", key);
      box.upper[i] = finite_number(value, "max", key);
    }
    if (!(box.lower[i] <= box.upper[i])) {
      fail_at(key, fmt::format("min must be <= max, got [{}, {}] {}", box.lower[i], box.upper[i], unit));
    }
    if (check_nominal && !(box.lower[i] <= nominal[i] && nominal[i] <= box.upper[i])) {
      fail_at(key, fmt::format("the box [{}, {}] {} must contain the nominal value {}", box.lower[i], box.upper[i],
                               unit, nominal[i]));
    }
    const Range& r = box_section().fields[i].doc.range;
    if (r.lo_inclusive ? box.lower[i] < r.lo : box.lower[i] <= r.lo) {
      fail_at(key, fmt::format("the box must stay {} {} {}, got lower bound {}", r.lo_inclusive ? ">=" : ">", r.lo,
                               unit, box.lower[i]));
    }
  }
  // A box reaching I_n > 2 I_T is intersected with the physical region (control::coefficient_box).
  return box;
}

}  // namespace

control::ParameterBox load_uncertainty_file(const std::string& path, const std::array<double, 6>& nominal) {
  return parse_uncertainty(read_json_file(path, "uncertainty"), nominal);
}

control::ParameterBox parse_uncertainty(const json& j, const std::array<double, 6>& nominal) {
  if (j.is_object() && (j.contains("sailcraft") || j.contains("environment"))) {
    throw input_error(fmt::format("uncertainty.{}: a physical key needs the case (use parse_uncertainty_box)",
                                  j.contains("sailcraft") ? "sailcraft" : "environment"));
  }
  return parse_coefficient_keys(j, nominal, false);
}

namespace {

/// The physical keys, each in its section; the order is the slot each sets in the design
/// (parse_uncertainty_box's to_parameters).
const Section<NoDraft>& sailcraft_section() {
  static const Section<NoDraft> s{
      "uncertainty.sailcraft",
      {
          {{"cm_offset", FieldKind::object, "m", {0.0, unbounded}, {}, "exact", "r_c, the c.p.–c.m. offset"}},
          {{"specular_fraction", FieldKind::object, "", {0.0, 1.0}, {}, "exact", "f_s"}},
          {{"drag_coefficient", FieldKind::object, "", {0.0, 10.0}, {}, "exact", "C_D"}},
          {{"sail_mass", FieldKind::object, "kg", {0.0, unbounded, false}, {}, "exact", "the sail's mass"}},
          {{"bus_mass", FieldKind::object, "kg", {0.0, unbounded, false}, {}, "exact", "the bus's mass"}},
          {{"sail_area", FieldKind::object, "m^2", {0.0, unbounded, false}, {}, "exact", "the sail's area"}},
          {{"inertia_normal",
            FieldKind::object,
            "kg m^2",
            {0.0, unbounded, false},
            {},
            "exact",
            "the I_n override of the plate + bus inertia"}},
          {{"inertia_transverse",
            FieldKind::object,
            "kg m^2",
            {0.0, unbounded, false},
            {},
            "exact",
            "the I_T override"}},
      }};
  return s;
}

const Section<NoDraft>& environment_section() {
  static const Section<NoDraft> s{
      "uncertainty.environment",
      {
          {{"density", FieldKind::object, "kg/m^3", {0.0, unbounded}, {}, "exact", "the air density"}},
          {{"solar_activity",
            FieldKind::object,
            "",
            {},
            {},
            "exact",
            "{\"min\", \"max\"}: levels (\"minimum\", \"mean\", \"maximum\") or F10.7 [sfu] in [50, 400]; "
            "nrlmsise00 cases only; not with density"}},
      }};
  return s;
}

/// The physical quantities, in slot order: (section, row).
struct PhysicalKey {
  std::string_view section;
  const FieldDoc* doc;
};
std::vector<PhysicalKey> physical_keys() {
  std::vector<PhysicalKey> k;
  for (const auto& f : sailcraft_section().fields) k.push_back({"sailcraft", &f.doc});
  k.push_back({"environment", &environment_section().fields[0].doc});  // density; the activity is its own slot
  return k;
}

std::string physical_range_text(const FieldDoc& k) {
  const std::string u = k.unit.empty() ? "" : fmt::format(" {}", k.unit);
  if (std::isinf(k.range.hi)) return fmt::format("{} 0{}", k.range.lo_inclusive ? ">=" : ">", u);
  return fmt::format("in [{}, {}]{}", k.range.lo, k.range.hi, u);
}

/// {"relative": r} or {"min": a, "max": b} around `nominal`, checked against the key's range.
std::pair<double, double> interval(const json& value, const std::string& path, double nominal, const FieldDoc& k,
                                   bool check_nominal) {
  if (!value.is_object())
    fail_at(path,
            fmt::format("must be an object with \"relative\", or \"min\" and \"max\", got {}", json_type_name(value)));
  check_object_keys(value, "uncertainty." + path, {"relative", "min", "max"});
  double a = 0.0, b = 0.0;
  if (value.contains("relative")) {
    if (value.size() != 1) fail_at(path, "give either \"relative\" or absolute bounds, not both");
    const double r = finite_number(value, "relative", path);
    if (!(r >= 0.0 && r < 1.0)) fail_at(path + ".relative", fmt::format("must be in [0, 1), got {}", r));
    a = nominal * (1.0 - r);
    b = nominal * (1.0 + r);
    if (a > b) std::swap(a, b);
  } else {
    a = finite_number(value, "min", path);
    b = finite_number(value, "max", path);
  }
  const std::string u = k.unit.empty() ? "" : fmt::format(" {}", k.unit);
  if (!(a <= b)) fail_at(path, fmt::format("min must be <= max, got [{}, {}]{}", a, b, u));
  if (check_nominal && !(a <= nominal && nominal <= b)) {
    fail_at(path, fmt::format("the box [{}, {}]{} must contain the nominal value {}", a, b, u, nominal));
  }
  const bool low_ok = k.range.lo_inclusive ? a >= k.range.lo : a > k.range.lo;
  if (!low_ok || b > k.range.hi) {
    fail_at(path, fmt::format("the box [{}, {}]{} holds a non-physical body: must stay {}, got {} {}", a, b, u,
                              physical_range_text(k), !low_ok ? "min" : "max", !low_ok ? a : b));
  }
  return {a, b};
}

/// The activity at F10.7 = x on the piecewise-linear path lo -> nominal -> hi.
atmosphere::SolarActivity activity_on_path(double x, double lo, const atmosphere::SolarActivity& a_lo, double nom,
                                           const atmosphere::SolarActivity& a_nom, double hi,
                                           const atmosphere::SolarActivity& a_hi) {
  const auto mix = [](const atmosphere::SolarActivity& a, const atmosphere::SolarActivity& b, double w) {
    return atmosphere::SolarActivity{a.f107 + w * (b.f107 - a.f107), a.f107a + w * (b.f107a - a.f107a),
                                     a.ap + w * (b.ap - a.ap)};
  };
  if (x <= nom) return nom > lo ? mix(a_lo, a_nom, (x - lo) / (nom - lo)) : a_nom;
  return hi > nom ? mix(a_nom, a_hi, (x - nom) / (hi - nom)) : a_nom;
}

}  // namespace

control::UncertaintyBox parse_uncertainty_box(const json& j, const Case& c, double spin, NominalCheck check) {
  const bool check_nominal = check == NominalCheck::required;
  const model::Coefficients& q = c.coefficients;
  const std::array<double, 6> nominal{q.tau_am, q.tau_sm, q.inertia_normal, q.inertia_transverse, q.orbit_rate, spin};
  if (!j.is_object()) throw input_error(fmt::format("uncertainty: must be a JSON object, got {}", json_type_name(j)));
  const bool physical = j.contains("sailcraft") || j.contains("environment");
  const control::ParameterBox coef = parse_coefficient_keys(j, nominal, true, check_nominal);
  if (!physical) return control::coefficient_box(coef);
  if (!c.design) {
    throw input_error(
        fmt::format("uncertainty.{}: the case is given by its coefficients; physical keys need its physical form "
                    "(sailcraft, orbit, environment)",
                    j.contains("sailcraft") ? "sailcraft" : "environment"));
  }
  const model::Design base = *c.design;
  control::UncertaintyBox box;
  // Which design input each physical dimension sets (index into physical_keys; 9 = activity).
  std::vector<std::size_t> slot;
  for (const std::string_view section : {"sailcraft", "environment"}) {
    const auto it = j.find(section);
    if (it == j.end()) continue;
    if (!it->is_object()) fail_at(std::string(section), fmt::format("must be an object, got {}", json_type_name(*it)));
    check_object_keys(*it, fmt::format("uncertainty.{}", section),
                      (section == "sailcraft" ? sailcraft_section() : environment_section()).keys());
  }
  const model::Sailcraft& sc = base.sailcraft;
  const model::Coefficients& k0 = c.coefficients;
  const std::array<double, 9> nominal_physical{sc.cm_offset,      sc.specular_fraction,  sc.drag_coefficient,
                                               sc.sail_mass,      sc.bus_mass,           sc.sail_area,
                                               k0.inertia_normal, k0.inertia_transverse, base.environment.density};
  const std::vector<PhysicalKey> keys = physical_keys();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const PhysicalKey& pk = keys[i];
    const auto sec = j.find(pk.section);
    if (sec == j.end() || !sec->contains(pk.doc->key)) continue;
    const std::string path = fmt::format("{}.{}", pk.section, pk.doc->key);
    const auto [a, b] = interval(sec->at(pk.doc->key), path, nominal_physical[i], *pk.doc, check_nominal);
    box.names.push_back(path);
    box.units.emplace_back(pk.doc->unit);
    box.nominal.push_back(nominal_physical[i]);
    box.lower.push_back(a);
    box.upper.push_back(b);
    slot.push_back(i);
  }
  // Solar activity: one dimension, F10.7 [sfu], through the NRLMSISE-00 orbit average.
  std::shared_ptr<std::vector<double>> table_x, table_log_rho;
  double act_nominal = 0.0;
  if (const auto env = j.find("environment"); env != j.end() && env->contains("solar_activity")) {
    const std::string path = "environment.solar_activity";
    if (env->contains("density"))
      fail_at(path, "give either environment.density or environment.solar_activity, not both");
    const model::Environment& be = base.environment;
    if (!be.atmosphere || be.atmosphere->model != atmosphere::AtmosphereModel::nrlmsise00 || be.density_explicit ||
        !be.atmosphere->nrlmsise) {
      fail_at(path,
              "needs the case's density from the \"nrlmsise00\" atmosphere (environment.atmosphere and "
              "environment.solar_activity, no explicit environment.density)");
    }
    const json& v = env->at("solar_activity");
    if (!v.is_object()) fail_at(path, fmt::format("must be an object {{\"min\", \"max\"}}, got {}", json_type_name(v)));
    check_object_keys(v, "uncertainty." + path, {"min", "max"});
    atmosphere::SolarActivity nom = be.atmosphere->nrlmsise->activity;
    auto end_of = [&](std::string_view which) {
      const auto it = v.find(which);
      if (it == v.end())
        fail_at(path + "." + std::string(which), "required key is missing (a level or an F10.7 [sfu])");
      if (it->is_string()) {
        const auto l = atmosphere::solar_activity_level_from_label(it->get<std::string>());
        if (!l) {
          fail_at(path + "." + std::string(which),
                  fmt::format("must be \"minimum\", \"mean\", \"maximum\" or an F10.7 [sfu], got \"{}\"",
                              it->get<std::string>()));
        }
        return atmosphere::solar_activity_of(*l);
      }
      if (!it->is_number()) {
        fail_at(path + "." + std::string(which),
                fmt::format("must be a level or an F10.7 [sfu], got {}", json_type_name(*it)));
      }
      const double f = it->get<double>();
      if (!std::isfinite(f) || f < atmosphere::f107_min || f > atmosphere::f107_max) {
        fail_at(path + "." + std::string(which), fmt::format("must be in [{}, {}] sfu (the model's range here), got {}",
                                                             atmosphere::f107_min, atmosphere::f107_max, f));
      }
      return atmosphere::SolarActivity{f, f, nom.ap};
    };
    const atmosphere::SolarActivity lo = end_of("min"), hi = end_of("max");
    if (!(lo.f107 <= hi.f107)) {
      fail_at(path, fmt::format("min must be <= max, got [{}, {}] sfu (F10.7)", lo.f107, hi.f107));
    }
    // Checked once for many cases: the path lo -> nominal -> hi is built through a nominal
    // inside the box (the result is not used; each case reads the box around its own).
    if (!check_nominal) nom.f107 = std::clamp(nom.f107, lo.f107, hi.f107);
    if (!(lo.f107 <= nom.f107 && nom.f107 <= hi.f107)) {
      fail_at(path, fmt::format("the box [{}, {}] sfu (F10.7) must contain the nominal activity's {} sfu", lo.f107,
                                hi.f107, nom.f107));
    }
    box.names.push_back(path);
    box.units.emplace_back("sfu");
    box.nominal.push_back(nom.f107);
    box.lower.push_back(lo.f107);
    box.upper.push_back(hi.f107);
    slot.push_back(keys.size());
    act_nominal = nom.f107;
    table_x = std::make_shared<std::vector<double>>();
    table_log_rho = std::make_shared<std::vector<double>>();
    constexpr int nodes = 65;
    atmosphere::AtmosphereSpec spec = *be.atmosphere;
    for (int n = 0; n < nodes; ++n) {
      const double x = lo.f107 + (hi.f107 - lo.f107) * n / (nodes - 1);
      spec.nrlmsise->activity = activity_on_path(x, lo.f107, lo, nom.f107, nom, hi.f107, hi);
      table_x->push_back(x);
      table_log_rho->push_back(
          std::log(atmosphere::atmosphere_density(spec, base.orbit.altitude, "uncertainty." + path)));
    }
    const double nominal_density = be.density;
    box.derived = [table_x, table_log_rho, act_nominal, nominal_density, lo, nom, hi,
                   at = box.names.size() - 1](const std::vector<double>& x) {
      const double f = x[at];
      const atmosphere::SolarActivity a = activity_on_path(f, lo.f107, lo, nom.f107, nom, hi.f107, hi);
      double rho = nominal_density;
      if (f != act_nominal) {
        const auto& tx = *table_x;
        std::size_t i = 0;
        while (i + 2 < tx.size() && f >= tx[i + 1]) ++i;
        const double w = (f - tx[i]) / (tx[i + 1] - tx[i]);
        rho = std::exp((*table_log_rho)[i] + w * ((*table_log_rho)[i + 1] - (*table_log_rho)[i]));
      }
      return std::vector<std::pair<std::string, double>>{
          {"f107", a.f107}, {"f107a", a.f107a}, {"ap", a.ap}, {"density", rho}};
    };
  }
  // The coefficient keys of a mixed box: factors on the mapped values (spin: the true spin).
  std::vector<std::size_t> coef_index;
  for (std::size_t i = 0; i < 6; ++i) {
    if (coef.lower[i] == coef.nominal[i] && coef.upper[i] == coef.nominal[i]) continue;
    if (!j.contains(control::uncertain_parameter_names[i])) continue;
    box.names.emplace_back(control::uncertain_parameter_names[i]);
    box.units.emplace_back(control::uncertain_parameter_units[i]);
    box.nominal.push_back(coef.nominal[i]);
    box.lower.push_back(coef.lower[i]);
    box.upper.push_back(coef.upper[i]);
    coef_index.push_back(i);
  }
  const std::size_t physical_dims = slot.size();
  const auto derived = box.derived;
  box.to_parameters = [base, slot, coef_index, physical_dims, nominal, derived,
                       spin](const std::vector<double>& x) -> std::optional<std::array<double, 6>> {
    model::Design d = base;
    model::Sailcraft& s = d.sailcraft;
    for (std::size_t n = 0; n < physical_dims; ++n) {
      const double v = x[n];
      switch (slot[n]) {
        case 0:
          s.cm_offset = v;
          break;
        case 1:
          s.specular_fraction = v;
          break;
        case 2:
          s.drag_coefficient = v;
          break;
        case 3:
          s.sail_mass = v;
          break;
        case 4:
          s.bus_mass = v;
          break;
        case 5:
          s.sail_area = v;
          break;
        case 6:
          s.inertia_normal = v;
          break;
        case 7:
          s.inertia_transverse = v;
          break;
        case 8:
          d.environment.density = v;
          break;
        default:
          d.environment.density = derived(x).back().second;
          break;
      }
    }
    const model::Coefficients k = model::coefficients_from_design(d);
    std::array<double, 6> p{k.tau_am, k.tau_sm, k.inertia_normal, k.inertia_transverse, k.orbit_rate, spin};
    for (std::size_t n = 0; n < coef_index.size(); ++n) {
      const std::size_t i = coef_index[n];
      const double v = x[physical_dims + n];
      p[i] = i == 5 ? v : p[i] * (v / nominal[i]);
    }
    if (p[2] > 2.0 * p[3]) return std::nullopt;  // no rigid body
    return p;
  };
  // Does the box reach outside the rigid bodies? The inertias are monotone in each input, so
  // the corners tell.
  {
    const std::size_t d = box.dimensions();
    bool outside = false;
    for (std::size_t mask = 0; d <= 16 && mask < (std::size_t{1} << d) && !outside; ++mask) {
      std::vector<double> x(d);
      for (std::size_t i = 0; i < d; ++i) x[i] = (mask >> i) & 1u ? box.upper[i] : box.lower[i];
      // A bound so far out that the derived body overflows (cm_offset 1e308: tau_am and I_T
      // are inf) is the box's fault: name the box's keys at that corner, not a derived quantity.
      const auto refuse = [&](const std::string& why) {
        std::string corner;
        for (std::size_t i = 0; i < d; ++i) corner += fmt::format("{}{} = {}", i ? ", " : "", box.names[i], x[i]);
        throw input_error(
            fmt::format("uncertainty: the box's corner at {} is not a body ({}); narrow the box", corner, why));
      };
      std::optional<std::array<double, 6>> p;
      try {
        p = box.to_parameters(x);
      } catch (const std::invalid_argument& e) {
        refuse(e.what());
      }
      outside = !p;
      for (std::size_t i = 0; p && i < p->size(); ++i) {
        if (!std::isfinite((*p)[i])) refuse(fmt::format("{} is {}", control::uncertain_parameter_names[i], (*p)[i]));
      }
    }
    if (outside) {
      box.region_note =
          "the box reaches inertias with I_n > 2 I_T, where no rigid body exists; the search and the "
          "sampling run over its intersection with I_n <= 2 I_T";
    }
  }
  if (check_nominal && !box.to_parameters(box.nominal)) {
    fail_at("sailcraft", "the nominal point is not a rigid body (I_n > 2 I_T)");
  }
  return box;
}

std::vector<SectionDoc> uncertainty_sections() {
  return {box_section().doc(), interval_section().doc(), sailcraft_section().doc(), environment_section().doc()};
}

control::UncertaintyBox load_uncertainty_box(const std::string& path, const Case& c, double spin) {
  return parse_uncertainty_box(read_json_file(path, "uncertainty"), c, spin);
}

std::function<control::UncertaintyBox(const Case&, double)> uncertainty_box_at(const nlohmann::json& j) {
  return [j](const Case& c, double spin) { return parse_uncertainty_box(j, c, spin); };
}

}  // namespace sailcone::config
