#include "sailcone/output/linear_output.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/constants.hpp"
#include "sailcone/control/potential_control.hpp"

namespace sailcone::output {

namespace {

ojson vec3(const Eigen::Vector3d& v) {
  return ojson::array({v.x(), v.y(), v.z()});
}
ojson cplx(std::complex<double> z) {
  return ojson::array({z.real(), z.imag()});
}
template <class T>
ojson opt(const std::optional<T>& v) {
  return v ? ojson(*v) : ojson(nullptr);
}

ojson signals_json(const std::vector<linear::Signal>& s) {
  ojson a = ojson::array();
  for (const linear::Signal& x : s) a.push_back({{"name", x.name}, {"unit", x.unit}, {"description", x.description}});
  return a;
}

ojson modes_json(const std::vector<linear::Mode>& modes) {
  ojson a = ojson::array();
  for (const linear::Mode& m : modes) {
    ojson j;
    j["eigenvalue"] = cplx(m.eigenvalue);
    if (m.multiplier) j["multiplier"] = cplx(*m.multiplier);
    j["natural_frequency"] = m.natural_frequency;
    j["natural_frequency_per_orbit"] = m.natural_frequency_per_orbit;
    j["damping_ratio"] = m.damping_ratio;
    j["time_to_half_orbits"] = opt(m.time_to_half_orbits);
    j["time_to_double_orbits"] = opt(m.time_to_double_orbits);
    j["name"] = m.name;
    a.push_back(std::move(j));
  }
  return a;
}

ojson disk_json(const linear::DiskMargin& d) {
  return {{"alpha", std::isfinite(d.alpha) ? ojson(d.alpha) : ojson(nullptr)},
          {"gain_low", d.gain_low},
          {"gain_high", opt(d.gain_high)},
          {"phase_deg", d.phase_deg},
          {"frequency", d.frequency}};
}

ojson margins_json(const linear::Margins& m) {
  ojson loops = ojson::array();
  for (const linear::LoopMargin& l : m.loops) {
    ojson j;
    j["input"] = l.input;
    j["loop"] = l.loop;
    j["gain_margin"] = opt(l.gain_margin);
    j["gain_margin_db"] = l.gain_margin ? ojson(20.0 * std::log10(*l.gain_margin)) : ojson(nullptr);
    j["gain_margin_frequency"] = opt(l.gain_margin_frequency);
    j["phase_margin_deg"] = l.phase_margin_deg;
    j["phase_margin_frequency"] = opt(l.phase_margin_frequency);
    j["disk_margin"] = disk_json(l.disk);
    j["dc_gain"] = opt(l.dc_gain);
    j["dc_gain_margin"] = opt(l.dc_gain_margin);
    loops.push_back(std::move(j));
  }
  return {{"closed_loop_stable", m.closed_loop_stable},
          {"loops", std::move(loops)},
          {"mimo_disk_margin", disk_json(m.mimo)}};
}

ojson model_json(const linear::StateSpace& s) {
  ojson j;
  j["chart"] = {{"name", s.chart}, {"e1_L", vec3(s.e1_L)}, {"e2_L", vec3(s.e2_L)}};
  j["states"] = signals_json(s.states);
  j["inputs"] = signals_json(s.inputs);
  j["outputs"] = signals_json(s.outputs);
  j["trivial"] = s.trivial;
  j["A"] = matrix_json(s.A);
  j["B"] = matrix_json(s.B);
  j["C"] = matrix_json(s.C);
  j["D"] = matrix_json(s.D);
  j["A_open"] = matrix_json(s.A_open);
  j["K"] = matrix_json(s.K);
  j["torque_residual"] = s.residual;
  return j;
}

std::string optional_number(const std::optional<double>& v) {
  return v ? fmt::format("{}", *v) : std::string();
}

std::string csv_text(std::string s) {
  for (char& c : s) {
    if (c == ',') c = ';';
  }
  return s;
}

}  // namespace

ojson matrix_json(const Eigen::MatrixXd& m) {
  ojson rows = ojson::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    ojson r = ojson::array();
    for (Eigen::Index k = 0; k < m.cols(); ++k) r.push_back(m(i, k));
    rows.push_back(std::move(r));
  }
  return rows;
}

ojson linear_document(const config::SimulationSpec& spec, const LinearAnalysis& a) {
  ojson j = document_header("sailcone.linear");
  j["case"] = case_json(spec.c);
  j["gain_convention"] = control::gain_convention;
  j["method"] = {
      {"model",
       "reduced attitude dynamics (n on S^2, omega_BL, and omega_n with the spin control; Eqs. 1-10, 17, 19, "
       "23, 65, 66, 70) linearized about each equilibrium by central differences in a gnomonic chart"},
      {"loop", "broken at the control-torque input: A = A_open - B K, commanded torque = -K x (negative feedback)"},
      {"margins",
       "per input with the other loops closed (gain margin as a ratio, phase margin in deg, as Octave's "
       "margin); balanced disk margins per loop and for the MIMO loop (unstructured: a lower bound on the "
       "multiloop margin)"},
      {"periodic",
       "sun off the normal: each periodic response's monodromy matrix (chart at orbit angle 0, rates in "
       "omega_o) and its Floquet exponents log(mu)/T (imaginary part modulo 2 pi / T)"}};
  j["autonomous"] = a.autonomous;
  j["orbit_rate"] = a.orbit_rate;
  j["omega_n"] = a.omega_n;
  j["spin_ratio"] = a.omega_n / a.orbit_rate;
  j["units"] = {{"A, A_open", "per the states' units: [d state_i/dt] / [state_j]; time in s"},
                {"B", "[d state_i/dt] per N m"},
                {"K", "N m per state unit"},
                {"eigenvalue", "1/s"},
                {"natural_frequency", "rad/s"},
                {"natural_frequency_per_orbit", "rad per rad of orbit angle (cycles per orbit)"},
                {"time_to_*_orbits", "orbits"},
                {"*_frequency", "rad/s"},
                {"gain_margin", "ratio"},
                {"phase_margin_deg", "deg"},
                {"omega_n, orbit_rate", "rad/s"},
                {"period", "s"},
                {"beta, phi", "rad"}};
  j["primary"] = a.primary ? ojson(a.equilibria[*a.primary].id + (a.equilibria[*a.primary].branch.empty()
                                                                      ? std::string()
                                                                      : " (" + a.equilibria[*a.primary].branch + ")"))
                           : ojson(nullptr);
  ojson eqs = ojson::array();
  for (const LinearEquilibrium& e : a.equilibria) {
    ojson x;
    x["id"] = e.id;
    x["branch"] = e.branch.empty() ? ojson(nullptr) : ojson(e.branch);
    x["beta"] = e.beta;
    x["phi"] = e.phi;
    x["n_L"] = vec3(e.model.n_L);
    x["control_target"] = e.control_target;
    x["stable"] = e.verdict == equilibria::Verdict::stable;
    x["verdict"] = equilibria::verdict_label(e.verdict);
    x["model"] = model_json(e.model);
    x["modes"] = modes_json(e.modes);
    x["margins"] = e.margins ? margins_json(*e.margins) : ojson(nullptr);
    eqs.push_back(std::move(x));
  }
  j["equilibria"] = std::move(eqs);
  ojson rs = ojson::array();
  for (const LinearResponse& r : a.responses) {
    ojson x;
    x["index"] = r.index;
    x["continues"] = opt(r.continues);
    x["period"] = r.orbit.period;
    x["subharmonic"] = r.orbit.subharmonic;
    x["verdict"] = equilibria::verdict_label(r.orbit.verdict);
    x["stable"] = r.orbit.verdict == equilibria::Verdict::stable;
    x["monodromy"] = matrix_json(r.orbit.monodromy);
    x["monodromy_chart"] =
        "gnomonic chart of n at orbit angle 0 (2 coordinates), omega_BL's tangent coordinates / "
        "omega_o, and omega_n / omega_o with the spin control";
    x["trivial"] = r.orbit.trivial;
    x["modes"] = modes_json(r.modes);
    rs.push_back(std::move(x));
  }
  j["periodic_responses"] = std::move(rs);
  ojson lost = ojson::array();
  for (const LostResponse& l : a.lost) {
    lost.push_back(
        {{"continues", l.continues}, {"n_L", vec3(l.n_L)}, {"lost_at_perturbation", l.lost_at}, {"reason", l.reason}});
  }
  j["lost"] = std::move(lost);
  return j;
}

void write_modes_csv(std::ostream& out, const LinearAnalysis& a) {
  out << "source,branch,stable,eigenvalue_re,eigenvalue_im,natural_frequency,natural_frequency_per_orbit,damping_ratio,"
         "time_to_half_orbits,time_to_double_orbits,name,multiplier_re,multiplier_im\n";
  for (const LinearEquilibrium& e : a.equilibria) {
    for (const linear::Mode& m : e.modes) {
      out << fmt::format("{},{},{},{},{},{},{},{},{},{},{},,\n", csv_text(e.id), csv_text(e.branch),
                         e.verdict == equilibria::Verdict::stable, m.eigenvalue.real(), m.eigenvalue.imag(),
                         m.natural_frequency, m.natural_frequency_per_orbit, m.damping_ratio,
                         optional_number(m.time_to_half_orbits), optional_number(m.time_to_double_orbits), m.name);
    }
  }
  for (const LinearResponse& r : a.responses) {
    for (const linear::Mode& m : r.modes) {
      out << fmt::format("response {},,{},{},{},{},{},{},{},{},{},{},{}\n", r.index,
                         r.orbit.verdict == equilibria::Verdict::stable, m.eigenvalue.real(), m.eigenvalue.imag(),
                         m.natural_frequency, m.natural_frequency_per_orbit, m.damping_ratio,
                         optional_number(m.time_to_half_orbits), optional_number(m.time_to_double_orbits), m.name,
                         m.multiplier->real(), m.multiplier->imag());
    }
  }
}

std::string linear_text(const LinearAnalysis& a) {
  std::ostringstream s;
  if (a.autonomous) {
    s << fmt::format("linear models at omega_n/omega_o = {:.6g} ({} equilibria)\n", a.omega_n / a.orbit_rate,
                     a.equilibria.size());
  } else {
    s << fmt::format("sun off the normal: {} periodic responses, their Floquet tables\n", a.responses.size());
  }
  for (const LinearEquilibrium& e : a.equilibria) {
    const bool named = e.id.rfind("equilibrium at", 0) != 0;  // an unnamed one says where it is already
    s << fmt::format("\n{}{}{}: {}{}\n", e.id, e.branch.empty() ? "" : " (" + e.branch + ")",
                     named ? fmt::format(" at beta = {:.4f} rad, phi = {:.4f} rad", e.beta, e.phi) : std::string(),
                     equilibria::verdict_label(e.verdict), e.control_target ? " (the control target)" : "");
    s << fmt::format("  {:>26}  {:>12}  {:>10}  {:>9}  {:>12}  {}\n", "eigenvalue [1/s]", "freq [rad/s]", "per orbit",
                     "zeta", "half [orbits]", "mode");
    for (const linear::Mode& m : e.modes) {
      s << fmt::format("  {:>12.5e} {:>+13.5e}  {:>12.5e}  {:>10.4f}  {:>9.5f}  {:>12}  {}\n", m.eigenvalue.real(),
                       m.eigenvalue.imag(), m.natural_frequency, m.natural_frequency_per_orbit, m.damping_ratio,
                       m.time_to_half_orbits ? fmt::format("{:.4g}", *m.time_to_half_orbits) : "-", m.name);
    }
    if (e.margins) {
      for (const linear::LoopMargin& l : e.margins->loops) {
        if (!l.loop) {
          s << fmt::format("  loop {}: no control law feeds it\n", l.input);
          continue;
        }
        s << fmt::format(
            "  loop {}: gain margin {}, phase margin {:.2f} deg{}, disk margin {:.4f}{}\n", l.input,
            l.gain_margin ? fmt::format("{:.4g} ({:+.2f} dB)", *l.gain_margin, 20.0 * std::log10(*l.gain_margin))
                          : std::string("infinite"),
            l.phase_margin_deg, l.phase_margin_frequency ? "" : " (|L| never crosses 1)", l.disk.alpha,
            l.dc_gain_margin ? fmt::format("; at DC a real eigenvalue crosses 0 at loop gain {:.4g}", *l.dc_gain_margin)
                             : std::string());
      }
      const linear::DiskMargin& d = e.margins->mimo;
      s << fmt::format("  MIMO disk margin {:.4f}: gains {:.4g} to {}, phase +-{:.2f} deg at once in every loop\n",
                       d.alpha, d.gain_low, d.gain_high ? fmt::format("{:.4g}", *d.gain_high) : "inf", d.phase_deg);
    }
  }
  for (const LinearResponse& r : a.responses) {
    s << fmt::format("\nresponse {}{}: {}, period {:.6g} s\n", r.index,
                     r.continues ? " (continues " + *r.continues + ")" : "", equilibria::verdict_label(r.orbit.verdict),
                     r.orbit.period);
    for (const linear::Mode& m : r.modes) {
      s << fmt::format("  mu = {:.6f} {:+.6f}i  |mu| = {:.6f}  exponent {:.5e} {:+.5e}i 1/s  zeta {:.4f}\n",
                       m.multiplier->real(), m.multiplier->imag(), std::abs(*m.multiplier), m.eigenvalue.real(),
                       m.eigenvalue.imag(), m.damping_ratio);
    }
  }
  return s.str();
}

ojson root_locus_document(const config::SimulationSpec& spec, const RootLocusAnalysis& a) {
  ojson j = document_header("sailcone.root_locus");
  j["case"] = case_json(spec.c);
  j["gain_convention"] = control::gain_convention;
  const linear::RootLocus& l = a.locus;
  j["gain"] = {{"key", fmt::format("simulation.controls.{}", linear::gain_key(l.gain))},
               {"unit", linear::gain_unit(l.gain)},
               {"config_value", l.config_gain}};
  j["target"] = a.target;
  j["omega_n"] = a.omega_n;
  j["orbit_rate"] = a.orbit_rate;
  j["units"] = {{"gain", std::string(linear::gain_unit(l.gain))},
                {"eigenvalues", "1/s"},
                {"frequency", "rad/s"},
                {"spectral_abscissa", "1/s"}};
  ojson cross = ojson::array();
  for (const linear::Crossing& c : l.crossings) {
    cross.push_back(
        {{"gain", c.gain},
         {"frequency", c.frequency},
         {"kind", c.kind},
         {"unstable_below", c.unstable_below},
         {"unstable_above", c.unstable_above},
         {"direction", c.stabilizing() ? "stabilizing as the gain grows" : "destabilizing as the gain grows"}});
  }
  j["crossings"] = std::move(cross);
  j["end_reason"] = l.end_reason.empty() ? ojson(nullptr) : ojson(l.end_reason);
  ojson pts = ojson::array();
  for (const linear::LocusPoint& p : l.points) {
    ojson ev = ojson::array();
    for (const auto& z : p.eigenvalues) ev.push_back(cplx(z));
    pts.push_back({{"gain", p.gain},
                   {"n_L", vec3(p.n_L)},
                   {"eigenvalues", std::move(ev)},
                   {"least_damping_ratio", p.least_damping_ratio},
                   {"spectral_abscissa", p.spectral_abscissa}});
  }
  j["points"] = std::move(pts);
  return j;
}

void write_root_locus_csv(std::ostream& out, const RootLocusAnalysis& a) {
  out << "gain,mode,eigenvalue_re,eigenvalue_im,least_damping_ratio,spectral_abscissa\n";
  for (const linear::LocusPoint& p : a.locus.points) {
    for (std::size_t i = 0; i < p.eigenvalues.size(); ++i) {
      out << fmt::format("{},{},{},{},{},{}\n", p.gain, i, p.eigenvalues[i].real(), p.eigenvalues[i].imag(),
                         p.least_damping_ratio, p.spectral_abscissa);
    }
  }
}

std::string root_locus_text(const RootLocusAnalysis& a) {
  std::ostringstream s;
  const linear::RootLocus& l = a.locus;
  s << fmt::format("root locus of {} in {} [{}]: {} gains", a.target, linear::gain_key(l.gain),
                   linear::gain_unit(l.gain), l.points.size());
  if (!l.points.empty()) s << fmt::format(" from {:.6g} to {:.6g}", l.points.front().gain, l.points.back().gain);
  s << "\n";
  if (l.crossings.empty()) s << "no crossing of the imaginary axis in the range\n";
  for (const linear::Crossing& c : l.crossings) {
    s << fmt::format("crossing at {} = {:.10g} {}: {}{}, {}\n", linear::gain_key(l.gain), c.gain,
                     linear::gain_unit(l.gain),
                     c.kind == "hopf" ? "a complex pair (Hopf)" : "a real eigenvalue through 0",
                     c.kind == "hopf" ? fmt::format(" at {:.6g} rad/s", c.frequency) : std::string(),
                     c.stabilizing() ? "stabilizing as the gain grows" : "destabilizing as the gain grows");
  }
  if (!l.end_reason.empty()) s << l.end_reason << "\n";
  return s.str();
}

}  // namespace sailcone::output
