#include "sailcone/output/periodic_output.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"

namespace sailcone::output {

namespace {

ojson vec3_json(const Eigen::Vector3d& v) {
  return ojson::array({v.x(), v.y(), v.z()});
}

ojson response_json(const PeriodicResponse& r) {
  ojson j;
  const periodic::PeriodicOrbit& o = r.orbit;
  j["period"] = o.period;
  j["subharmonic"] = o.subharmonic;
  j["continues"] = r.continues ? ojson(*r.continues) : ojson(nullptr);
  j["continues_n_L"] = r.continues_n_L ? vec3_json(*r.continues_n_L) : ojson(nullptr);
  j["found_from"] = r.found_from;
  j["reference_n_L"] = vec3_json(r.reference_L);
  j["reference_source"] = r.reference_source;
  j["pointing_error_mean_deg"] = r.pointing_error_mean * constants::deg_per_rad;
  j["pointing_error_max_deg"] = r.pointing_error_max * constants::deg_per_rad;
  j["pointing_error_peak_to_peak_deg"] = r.pointing_error_peak_to_peak * constants::deg_per_rad;
  ojson mu = ojson::array();
  for (const auto& m : o.multipliers) mu.push_back(ojson::array({m.real(), m.imag()}));
  j["floquet_multipliers"] = std::move(mu);
  j["max_multiplier_modulus"] = o.max_multiplier_modulus;
  j["trivial_multipliers"] = o.trivial;
  j["stable"] = o.verdict == equilibria::Verdict::stable;
  j["verdict"] = equilibria::verdict_label(o.verdict);
  j["newton_residual"] = o.newton_residual;
  j["newton_iterations"] = o.iterations;
  j["crosses_kink"] = o.crosses_kink;
  ojson t = ojson::array(), beta = ojson::array(), phi = ojson::array(), n = ojson::array(), err = ojson::array();
  for (const auto& s : r.samples) {
    t.push_back(s.t);
    beta.push_back(s.beta);
    phi.push_back(s.phi);
    n.push_back(vec3_json(s.n_L));
    err.push_back(s.pointing_error * constants::deg_per_rad);
  }
  j["samples"] = {{"t", std::move(t)},
                  {"beta", std::move(beta)},
                  {"phi", std::move(phi)},
                  {"n_L", std::move(n)},
                  {"pointing_error_deg", std::move(err)}};
  return j;
}

}  // namespace

ojson periodic_document(const config::SimulationSpec& spec, const PeriodicAnalysis& a,
                        const PeriodicAnalysisOptions& options) {
  ojson j = document_header("sailcone.periodic");
  j["case"] = case_json(spec.c);
  j["gain_convention"] = control::gain_convention;
  const periodic::PeriodicOptions& o = options.solver;
  j["method"] = {
      {"model",
       "reduced attitude dynamics (n on S^2, omega_BL, omega_n; Eqs. 1-10, 17, 19, 23, 65, 66, 70) with the "
       "sun fixed in inertial space: T-periodic in L"},
      {"solver", fmt::format("multiple shooting, {} segments per period, Newton on gnomonic charts of the sphere; "
                             "monodromy from the variational equations",
                             o.segments)},
      {"starts",
       "each equilibrium of the unperturbed case continued in the perturbation size lambda 0 -> 1, and "
       "the end state of the config's simulation"},
      {"newton_tolerance", o.tolerance},
      {"integrator_relative_tolerance", o.relative_tolerance},
      {"integrator_absolute_tolerance", o.absolute_tolerance},
      {"marginal_tolerance", o.marginal_tolerance},
      {"stability", "stable when every non-trivial Floquet multiplier has |mu| < 1 - marginal_tolerance"},
      {"samples_per_period", o.samples}};
  if (spec.plant.orbit.eccentric() || spec.plant.orbit.shadow || spec.plant.orbit.density_profile) {
    j["method"]["orbit"] = fmt::format(
        "{}{}{}",
        spec.plant.orbit.density_profile
            ? "NRLMSISE-00 density along the orbit: drag scaled by rho(M) / rho_average (the date's revolution, "
              "repeated); "
            : "",
        spec.plant.orbit.eccentric()
            ? fmt::format("eccentric (e = {}): L turns at the true anomaly's rate, drag along the actual velocity "
                          "scaled by rho(r) v^2, gravity gradient by (a/r)^3; the period is the anomalistic one; ",
                          spec.plant.orbit.eccentricity)
            : std::string(),
        spec.plant.orbit.shadow ? "the solar torque off in the Earth's cylindrical shadow" : "no shadow");
  }
  j["orbit_period"] = a.period;
  j["autonomous"] = a.autonomous;
  j["units"] = {{"period", "s"},
                {"samples.t", "s"},
                {"samples.beta", "rad"},
                {"samples.phi", "rad"},
                {"samples.n_L", "unit vector in L (r, v, o)"},
                {"pointing_error_*_deg", "deg"}};
  ojson list = ojson::array();
  for (const PeriodicResponse& r : a.responses) list.push_back(response_json(r));
  j["periodic_orbits"] = std::move(list);
  ojson lost = ojson::array();
  for (const LostResponse& l : a.lost) {
    lost.push_back({{"continues", l.continues},
                    {"n_L", vec3_json(l.n_L)},
                    {"lost_at_perturbation", l.lost_at},
                    {"reason", l.reason}});
  }
  j["lost"] = std::move(lost);
  return j;
}

void write_periodic_csv(std::ostream& out, const PeriodicAnalysis& a) {
  out << "response,t_s,beta_rad,phi_rad,n_r,n_v,n_o,pointing_error_deg\n";
  for (std::size_t i = 0; i < a.responses.size(); ++i) {
    for (const auto& s : a.responses[i].samples) {
      out << fmt::format("{},{},{},{},{},{},{},{}\n", i, s.t, s.beta, s.phi, s.n_L.x(), s.n_L.y(), s.n_L.z(),
                         s.pointing_error * constants::deg_per_rad);
    }
  }
}

std::string periodic_text(const PeriodicAnalysis& a) {
  std::string s =
      fmt::format("periodic responses (period T = {:.1f} s{}): {} found, {} lost\n", a.period,
                  a.autonomous ? "; sun on the normal: they are equilibria" : "", a.responses.size(), a.lost.size());
  // The column as wide as its longest entry: "equilibrium at beta = 1.3618, phi = -1.4067 rad"
  // was cut to "equilibrium at bet" (issue 31 item 9).
  std::size_t width = 18;
  for (const PeriodicResponse& r : a.responses) width = std::max(width, r.continues ? r.continues->size() : 1);
  s += fmt::format("  #  {:<{}} mean[deg]  max[deg]   p-p[deg]  max|mu|      verdict\n", "continues", width);
  for (std::size_t i = 0; i < a.responses.size(); ++i) {
    const PeriodicResponse& r = a.responses[i];
    s += fmt::format("  {:<2} {:<{}} {:>9.4f} {:>9.4f} {:>10.4f}  {:<11.4g}  {}{}{}\n", i,
                     r.continues ? *r.continues : std::string("-"), width,
                     r.pointing_error_mean * constants::deg_per_rad, r.pointing_error_max * constants::deg_per_rad,
                     r.pointing_error_peak_to_peak * constants::deg_per_rad, r.orbit.max_multiplier_modulus,
                     equilibria::verdict_label(r.orbit.verdict),
                     std::find(r.found_from.begin(), r.found_from.end(), "simulation end state") != r.found_from.end()
                         ? "  (the simulation settles here)"
                         : "",
                     r.orbit.subharmonic != 1 ? fmt::format("  (period {} T)", r.orbit.subharmonic) : "");
  }
  for (const LostResponse& l : a.lost) {
    s += fmt::format("  lost: {} at perturbation {:.4f} of the config's: {}\n", l.continues, l.lost_at, l.reason);
  }
  return s;
}

}  // namespace sailcone::output
