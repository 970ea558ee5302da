#include "sailcone/output/bifurcation_curve_output.hpp"

#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace sailcone::output {

namespace {
/// How the equilibrium curves (Hopf, fold, branch point) locate their codimension-two points.
const std::string kLocated =
    "located on the curve (regula falsi in the arclength from the point before, by the same corrector; linear "
    "interpolation between the two points where that fails)";
}  // namespace

ojson bifurcation_curve_document(const config::SimulationSpec& spec, const BifurcationCurveResult& r) {
  ojson j = document_header("sailcone.bifurcation_curve");
  j["case"] = case_json(spec.c);
  j["parameter"] = r.parameter;
  j["parameter2"] = r.parameter2;
  j["follow"] = r.follow;
  j["start"] = {{"response", r.start}, {"p1", r.start_p1}, {"p2", r.start_p2}};
  const bool fold = r.follow == "fold";
  const bool ns = r.follow == "neimark_sacker";
  const bool pd = r.follow == "period_doubling";
  const bool cycle_fold = fold && r.forced;
  j["stop_reason"] = curve_stop_reason(r);
  if (pd) {
    j["method"] = {
        {"curve",
         "pseudo-arclength on the zero set of the test function |mu| - 1 of the real Floquet multiplier at -1 "
         "(each point's response solved by the shooting Newton), in the box's scaled coordinates; gradient by "
         "forward differences, secant corrector orthogonal to the tangent"},
        {"codim2",
         "generalized_period_doubling: the flip coefficient c changes sign; resonance_1_2: a second multiplier "
         "reaches -1 (or the real one meets another and leaves the axis: the curve ends); fold_flip, "
         "flip_neimark_sacker: another multiplier crosses the unit circle at +1, or as a complex pair; each (but an "
         "end) located on the curve: the point on the chord's normal corrected onto the curve, regula falsi along the "
         "chord (linear interpolation where that fails)"}};
  } else if (cycle_fold) {
    j["method"] = {
        {"curve",
         "pseudo-arclength on the multiple-shooting equations of the periodic response bordered by the fold condition "
         "g = 0 of a minimally augmented system (Govaerts): [J b; c^T 0] [v; g] = [0; 1], b and c the previous point's "
         "null vectors; dg/dz = -w^T (dJ/dz) v by mixed second differences"},
        {"codim2",
         "cusp: the fold's quadratic coefficient a = 1/2 w^T D^2F(v, v) of the shooting equations changes sign (v, w "
         "oriented continuously by the bordering); resonance_1_1, fold_flip, fold_neimark_sacker: another multiplier "
         "crosses the unit circle at +1, at -1, or as a complex pair; "
         "grazing_aerodynamic, grazing_solar, grazing_potential: the fold's response touches a kink surface of the "
         "torques (the least or largest value over the period of n.v, n.s or n.n_o passes through zero, or an end "
         "stalls within 2e-3 of it), where the shooting equations are not smooth; each (but an end) located on the "
         "curve: the curve followed again from the point before by the same corrector, regula falsi in the arclength "
         "(linear interpolation between the two points where that fails)"}};
  } else if (ns) {
    j["method"] = {
        {"curve",
         "pseudo-arclength on the zero set of the test function |mu| - 1 of the critical pair of Floquet multipliers "
         "(each point's response solved by the shooting Newton), in the box's scaled coordinates; gradient by "
         "forward differences, secant corrector orthogonal to the tangent"},
        {"codim2",
         "resonance_1_3, resonance_1_4: the pair's argument passes 2 pi/3, pi/2; resonance_1_1, resonance_1_2: "
         "the pair meets the real axis at +1, -1 (the curve ends); chenciner: the normal-form coefficient d changes "
         "sign; fold_neimark_sacker, flip_neimark_sacker, double_neimark_sacker: another multiplier crosses the "
         "unit circle at +1, at -1, or as a second pair; each located on the curve (the point on the chord's normal "
         "corrected onto the curve, regula falsi along the chord), but resonance_1_1 and resonance_1_2 where Im mu "
         "changes sign between two points, by linear interpolation"}};
  } else if (r.follow == "nonsmooth_fold") {
    j["method"] = {
        {"curve",
         "pseudo-arclength on the equilibrium and the kink function it lies on (n.v, n.s or n.n_o: a boundary "
         "equilibrium of the piecewise-smooth field), Jacobian by central differences, the chart re-centred on every "
         "point; each point's kind by Feigin's condition on the one-sided Jacobians J+ and J- (differences 1e-5 into "
         "each side): nonsmooth_fold where det J+ det J- < 0, border_crossing where > 0"},
        {"codim2",
         "boundary_fold: det J+ or det J- changes sign (a smooth fold curve of that side ends on the kink); "
         "boundary_hopf: a complex pair of J+ or J- crosses the imaginary axis (a Hopf curve of that side ends on "
         "the kink); " +
             kLocated}};
  } else if (r.follow == "branch_point") {
    j["method"] = {
        {"curve",
         "pseudo-arclength on the equilibrium and the minimally augmented fold function g of [A b; c^T 0] [v; g] = "
         "[0; 1] (Govaerts; A the chart Jacobian, b and c its left and right null vectors at the step's start), which "
         "at a symmetric branch point is zero through the antisymmetric direction; Jacobian by central differences, "
         "the chart re-centred on every point"},
        {"codim2",
         "bogdanov_takens: the product of the other eigenvalues changes sign, or the curve ends with a second real "
         "eigenvalue going to zero; zero_hopf: the other pair's real part changes sign; no cusp (a = 1/2 w^T D^2 f(v, "
         "v) is zero at a symmetric branch point: fold_coefficient is the check); " +
             kLocated}};
  } else if (fold) {
    j["method"] = {
        {"curve",
         "pseudo-arclength on the equilibrium and the minimally augmented fold function g of [A b; c^T 0] [v; g] = "
         "[0; 1] (Govaerts, MatCont's LP curve; A the chart Jacobian, b and c its left and right null vectors at the "
         "step's start: smooth through a Bogdanov-Takens point), Jacobian by central differences, the chart "
         "re-centred on every point"},
        {"codim2",
         "cusp: the fold's quadratic coefficient a = 1/2 w^T D^2 f(v, v) changes sign (not through the pole at a "
         "Bogdanov-Takens point); bogdanov_takens: the product of the other eigenvalues changes sign, or the curve "
         "ends with a second real eigenvalue going to zero; zero_hopf: the other pair's real part changes sign; " +
             kLocated}};
  } else {
    j["method"] = {
        {"curve",
         "pseudo-arclength on the equilibrium and the real part of the critical pair (a minimally augmented Hopf "
         "system), Jacobian by central differences, the chart re-centred on every point"},
        {"codim2",
         "generalized_hopf: the first Lyapunov coefficient changes sign; bogdanov_takens: the pair's frequency goes "
         "to zero; zero_hopf: the product of the other eigenvalues changes sign; double_hopf: the other pair's real "
         "part changes sign; " +
             kLocated}};
  }
  ojson pts = ojson::array();
  for (const periodic::CycleFoldCurvePoint& p : r.cycle_fold_curve.points) {
    const Eigen::Vector3d& n = p.nodes.front().n_L;
    pts.push_back({{"p1", p.p1},
                   {"p2", p.p2},
                   {"type", r.follow},
                   {"multipliers", complex_list_json(p.multipliers)},
                   {"lyapunov_coefficient", nullptr},
                   {"fold_coefficient", p.fold_coefficient},
                   {"n_L", ojson::array({n.x(), n.y(), n.z()})}});
  }
  for (const periodic::NeimarkSackerCurvePoint& p : r.neimark_sacker_curve.points) {
    const Eigen::Vector3d& n = p.nodes.front().n_L;
    pts.push_back({{"p1", p.p1},
                   {"p2", p.p2},
                   {"type", r.follow},
                   {"multipliers", complex_list_json(p.multipliers)},
                   {"theta", p.theta},
                   {"lyapunov_coefficient", p.coefficient ? ojson(*p.coefficient) : ojson(nullptr)},
                   {"criticality", p.criticality},
                   {"n_L", ojson::array({n.x(), n.y(), n.z()})}});
  }
  for (const periodic::PeriodDoublingCurvePoint& p : r.period_doubling_curve.points) {
    const Eigen::Vector3d& n = p.nodes.front().n_L;
    pts.push_back({{"p1", p.p1},
                   {"p2", p.p2},
                   {"type", r.follow},
                   {"multipliers", complex_list_json(p.multipliers)},
                   {"multiplier", p.critical},
                   {"lyapunov_coefficient", p.coefficient ? ojson(*p.coefficient) : ojson(nullptr)},
                   {"criticality", p.criticality},
                   {"n_L", ojson::array({n.x(), n.y(), n.z()})}});
  }
  const bool boundary = r.follow == "nonsmooth_fold";
  for (const periodic::HopfCurvePoint& p : r.curve.points) {
    ojson pt = {{"p1", p.p1},
                {"p2", p.p2},
                {"type", boundary ? p.border : r.follow},
                {"eigenvalues", complex_list_json(p.eigenvalues)},
                {"frequency", p.frequency},
                {"lyapunov_coefficient", p.lyapunov_coefficient ? ojson(*p.lyapunov_coefficient) : ojson(nullptr)},
                {"n_L", ojson::array({p.n_L.x(), p.n_L.y(), p.n_L.z()})}};
    if (fold || r.follow == "branch_point") {
      pt["fold_coefficient"] = p.fold_coefficient ? ojson(*p.fold_coefficient) : ojson(nullptr);
    }
    if (boundary) pt["eigenvalues_negative_side"] = complex_list_json(p.eigenvalues_negative_side);
    pts.push_back(std::move(pt));
  }
  j["points"] = std::move(pts);
  ojson c2 = ojson::array();
  for (const periodic::Codim2Point& c : curve_codim2(r)) {
    c2.push_back({{"type", c.type}, {"p1", c.p1}, {"p2", c.p2}, {"point", c.point}});
  }
  j["codim2"] = std::move(c2);
  j["units"] = {{"p1", "the parameter's own unit"},
                {"p2", "the parameter2's own unit"},
                {"eigenvalues", "lambda / omega_o"},
                {"frequency", "rad/s"},
                {"lyapunov_coefficient", "the chart's (periodic/hopf_criticality): only its sign is physical"}};
  if (fold) j["units"]["fold_coefficient"] = "the chart's: only its sign is physical (it changes at a cusp)";
  if (r.follow == "branch_point") {
    j["units"]["fold_coefficient"] = "the chart's: zero at a symmetric branch point (its size is the symmetry's check)";
  }
  if (boundary) {
    j["units"]["eigenvalues"] = "lambda / omega_o, of the one-sided Jacobian where the kink function is positive";
    j["units"]["eigenvalues_negative_side"] = "lambda / omega_o, of the one-sided Jacobian where it is negative";
  }
  if (cycle_fold) {
    j["units"] = {
        {"p1", "the parameter's own unit"},
        {"p2", "the parameter2's own unit"},
        {"multipliers", "[re, im], |mu| descending (one is +1: the fold's)"},
        {"fold_coefficient",
         "a of the shooting equations (chart coordinates): only its sign is physical (it changes at a cusp)"}};
  }
  if (pd) {
    j["units"] = {{"p1", "the parameter's own unit"},
                  {"p2", "the parameter2's own unit"},
                  {"multipliers", "[re, im], |mu| descending"},
                  {"multiplier", "the real multiplier at -1"},
                  {"lyapunov_coefficient",
                   "c of the period map's flip normal form eta -> -eta + c eta^3 "
                   "(numeric/period_doubling_coefficient), in the chart at node 0: c > 0 supercritical, c < 0 "
                   "subcritical; only its sign is physical"}};
  }
  if (ns) {
    j["units"] = {{"p1", "the parameter's own unit"},
                  {"p2", "the parameter2's own unit"},
                  {"multipliers", "[re, im], |mu| descending"},
                  {"theta", "rad: the argument of the critical pair's member with Im > 0"},
                  {"lyapunov_coefficient",
                   "d of the period map's normal form (numeric/neimark_sacker_coefficient), in the chart at node 0: "
                   "d < 0 supercritical, d > 0 subcritical; only its sign is physical"}};
  }
  return j;
}

void write_bifurcation_curve_csv(std::ostream& out, const BifurcationCurveResult& r) {
  if (r.follow == "period_doubling") {
    out << fmt::format("{},{},mu,lyapunov_coefficient,n_L_r,n_L_v,n_L_o\n", r.parameter, r.parameter2);
    for (const periodic::PeriodDoublingCurvePoint& p : r.period_doubling_curve.points) {
      const Eigen::Vector3d& n = p.nodes.front().n_L;
      out << fmt::format("{},{},{},{},{},{},{}\n", p.p1, p.p2, p.critical,
                         p.coefficient ? fmt::format("{}", *p.coefficient) : std::string(), n.x(), n.y(), n.z());
    }
    return;
  }
  if (r.follow == "neimark_sacker") {
    out << fmt::format("{},{},theta_rad,mu_modulus,lyapunov_coefficient,n_L_r,n_L_v,n_L_o\n", r.parameter,
                       r.parameter2);
    for (const periodic::NeimarkSackerCurvePoint& p : r.neimark_sacker_curve.points) {
      const Eigen::Vector3d& n = p.nodes.front().n_L;
      out << fmt::format("{},{},{},{},{},{},{},{}\n", p.p1, p.p2, p.theta, std::abs(p.critical),
                         p.coefficient ? fmt::format("{}", *p.coefficient) : std::string(), n.x(), n.y(), n.z());
    }
    return;
  }
  const bool fold = r.follow == "fold";
  if (fold && r.forced) {
    out << fmt::format("{},{},fold_coefficient,n_L_r,n_L_v,n_L_o\n", r.parameter, r.parameter2);
    for (const periodic::CycleFoldCurvePoint& p : r.cycle_fold_curve.points) {
      const Eigen::Vector3d& n = p.nodes.front().n_L;
      out << fmt::format("{},{},{},{},{},{}\n", p.p1, p.p2, p.fold_coefficient, n.x(), n.y(), n.z());
    }
    return;
  }
  if (r.follow == "nonsmooth_fold") {
    out << fmt::format("{},{},kind,n_L_r,n_L_v,n_L_o\n", r.parameter, r.parameter2);
    for (const periodic::HopfCurvePoint& p : r.curve.points) {
      out << fmt::format("{},{},{},{},{},{}\n", p.p1, p.p2, p.border, p.n_L.x(), p.n_L.y(), p.n_L.z());
    }
    return;
  }
  const bool real = fold || r.follow == "branch_point";
  out << fmt::format("{},{},frequency_rad_s,{},n_L_r,n_L_v,n_L_o\n", r.parameter, r.parameter2,
                     real ? "fold_coefficient" : "lyapunov_coefficient");
  for (const periodic::HopfCurvePoint& p : r.curve.points) {
    const std::optional<double>& c = real ? p.fold_coefficient : p.lyapunov_coefficient;
    out << fmt::format("{},{},{},{},{},{},{}\n", p.p1, p.p2, p.frequency, c ? fmt::format("{}", *c) : std::string(),
                       p.n_L.x(), p.n_L.y(), p.n_L.z());
  }
}

std::string bifurcation_curve_text(const BifurcationCurveResult& r) {
  const bool ns = r.follow == "neimark_sacker";
  const bool pd = r.follow == "period_doubling";
  const bool cycle_fold = r.follow == "fold" && r.forced;
  const std::size_t n = ns           ? r.neimark_sacker_curve.points.size()
                        : pd         ? r.period_doubling_curve.points.size()
                        : cycle_fold ? r.cycle_fold_curve.points.size()
                                     : r.curve.points.size();
  std::string s =
      fmt::format("{} curve in ({}, {}) through {} = {:.8g}, {} = {} ({}): {} points; {}\n", r.follow, r.parameter,
                  r.parameter2, r.parameter, r.start_p1, r.parameter2, r.start_p2, r.start, n, curve_stop_reason(r));
  if (pd && n > 0) {
    for (const auto* p : {&r.period_doubling_curve.points.front(), &r.period_doubling_curve.points.back()}) {
      s += fmt::format(
          "  end: {} = {:.8g}, {} = {:.8g}, multiplier {:.8g}{}\n", r.parameter, p->p1, r.parameter2, p->p2,
          p->critical,
          p->coefficient ? fmt::format(", {} (c = {:.4g})", p->criticality, *p->coefficient) : std::string());
    }
  } else if (cycle_fold && n > 0) {
    for (const auto* p : {&r.cycle_fold_curve.points.front(), &r.cycle_fold_curve.points.back()}) {
      s += fmt::format("  end: {} = {:.8g}, {} = {:.8g}, fold coefficient {:.4g}\n", r.parameter, p->p1, r.parameter2,
                       p->p2, p->fold_coefficient);
    }
  } else if (ns && n > 0) {
    for (const auto* p : {&r.neimark_sacker_curve.points.front(), &r.neimark_sacker_curve.points.back()}) {
      s += fmt::format(
          "  end: {} = {:.8g}, {} = {:.8g}, multipliers at {:.4g} rad{}\n", r.parameter, p->p1, r.parameter2, p->p2,
          p->theta, p->coefficient ? fmt::format(", {} (d = {:.4g})", p->criticality, *p->coefficient) : std::string());
    }
  } else if (r.follow == "nonsmooth_fold" && n > 0) {
    for (const auto* p : {&r.curve.points.front(), &r.curve.points.back()}) {
      s += fmt::format("  end: {} = {:.8g}, {} = {:.8g}, {}\n", r.parameter, p->p1, r.parameter2, p->p2, p->border);
    }
  } else if (n > 0) {
    for (const auto* p : {&r.curve.points.front(), &r.curve.points.back()}) {
      s += fmt::format(
          "  end: {} = {:.8g}, {} = {:.8g}, frequency {:.4g} rad/s{}\n", r.parameter, p->p1, r.parameter2, p->p2,
          p->frequency,
          p->lyapunov_coefficient
              ? fmt::format(", {} (l1 = {:.4g})", *p->lyapunov_coefficient < 0.0 ? "supercritical" : "subcritical",
                            *p->lyapunov_coefficient)
              : std::string());
    }
  }
  const auto& codim2 = curve_codim2(r);
  for (const periodic::Codim2Point& c : codim2) {
    s += fmt::format("  {} at {} = {:.8g}, {} = {:.8g}\n", c.type, r.parameter, c.p1, r.parameter2, c.p2);
  }
  if (codim2.empty()) s += "  no codimension-two point on the way\n";
  return s;
}

}  // namespace sailcone::output
