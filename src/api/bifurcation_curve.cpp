#include "sailcone/api/bifurcation_curve.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "sailcone/api/continuation.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/periodic/kink_grazing.hpp"

namespace sailcone {

namespace {

/// The number at a key path of the config, if it is set there.
std::optional<double> config_value(const nlohmann::json& j, const std::string& path) {
  const nlohmann::json* at = &j;
  std::size_t begin = 0;
  while (begin <= path.size()) {
    const std::size_t end = std::min(path.find('.', begin), path.size());
    const std::string key = path.substr(begin, end - begin);
    if (!at->is_object() || !at->contains(key)) return std::nullopt;
    at = &(*at)[key];
    begin = end + 1;
  }
  return at->is_number() ? std::optional<double>(at->get<double>()) : std::nullopt;
}

double spin_of(const config::SimulationSpec& spec) {
  const sim::Plant& p = spec.plant;
  return p.controls.spin_gain > 0.0 ? p.controls.spin_setpoint * (1.0 + p.imperfections.spin_setpoint_error)
                                    : spec.initial_spin_ratio * spec.plant.coefficients.orbit_rate;
}

/// A curve's options with the box and the step bounds of the façade's.
template <class CurveOptions>
CurveOptions curve_options(double p1_min, double p1_max, double p2_min, double p2_max,
                           const BifurcationCurveOptions& o) {
  CurveOptions c;
  c.p1_min = p1_min;
  c.p1_max = p1_max;
  c.p2_min = p2_min;
  c.p2_max = p2_max;
  c.max_points = o.max_points;
  c.max_step = o.max_step;
  return c;
}

}  // namespace

void BifurcationCurveOptions::validate() const {
  static const std::vector<std::string> kinds{"fold",         "hopf",          "neimark_sacker", "period_doubling",
                                              "branch_point", "nonsmooth_fold"};
  if (std::find(kinds.begin(), kinds.end(), follow) == kinds.end()) {
    throw input_error(
        fmt::format("follow: must be one of {}, got '{}'", fmt::join(kinds, ", "), follow.substr(0, 100)));
  }
  if (parameter2.empty()) throw input_error("parameter2: give the second config key");
  if (parameter2 == parameter)
    throw input_error(fmt::format("parameter2: must differ from parameter, got '{}'", parameter2));
  if (from2.has_value() != to2.has_value()) {
    throw input_error(fmt::format("{}: give from2 and to2 together (or neither), got only {} = {}",
                                  from2 ? "to2" : "from2", from2 ? "from2" : "to2", from2 ? *from2 : *to2));
  }
  if (from2 && !(std::isfinite(*from2) && std::isfinite(*to2) && *from2 != *to2)) {
    throw input_error(fmt::format("from2, to2: must be finite and different, got {} and {}", *from2, *to2));
  }
  if (max_points < 2 || max_points > 10000) {
    throw input_error(fmt::format("max_points: must be in [2, 10000], got {}", max_points));
  }
  if (!(std::isfinite(max_step) && max_step >= 1e-4 && max_step <= 1.0)) {
    throw input_error(fmt::format("max_step: must be in [0.0001, 1], got {}", max_step));
  }
}

BifurcationCurveResult continue_bifurcation_curve(const config::SimulationDocument& config,
                                                  const BifurcationCurveOptions& options) {
  options.validate();
  const bool forced_type = options.follow == "neimark_sacker" || options.follow == "period_doubling";
  const std::optional<double> v2 = config_value(config.json(), options.parameter2);
  if (!v2 && !options.from2) {
    throw input_error(fmt::format("parameter2: {} is not set in the config; set it or give from2 and to2",
                                  options.parameter2.substr(0, 200)));
  }
  // K2 as the config layer checks it (an unknown key with the nearest one, a value out of its
  // range), before any work: inside the tracers a refused value is only a failed step.
  {
    const config::SimulationFamily family2 = config.family(options.parameter2);
    if (options.from2) {
      (void)family2(*options.from2);
      (void)family2(*options.to2);
    } else {
      (void)family2(*v2);
    }
  }
  // The one-parameter run: the first point of the followed type on the chosen branch.
  ContinuationOptions co;
  co.parameter = options.parameter;
  co.from = options.from;
  co.to = options.to;
  co.start = options.start;
  co.max_points = 400;
  const ContinuationResult run = continue_response(config, co);
  if (!run.autonomous && options.follow == "branch_point") {
    throw input_error(
        "follow: branch-point curves of periodic responses (the forced case: the sun off the normal) are not traced in "
        "two parameters; branch-point curves of equilibria (the sun on the normal) are, and so are neimark_sacker, "
        "period_doubling and fold curves of the forced case");
  }
  if (!run.autonomous && options.follow == "nonsmooth_fold") {
    throw input_error(
        "follow: nonsmooth-fold curves of periodic responses (the forced case: the sun off the normal) are not traced "
        "in two parameters; nonsmooth-fold curves of equilibria (the sun on the normal) are");
  }
  if (!run.autonomous && options.follow == "hopf") {
    throw input_error(fmt::format(
        "simulation.imperfections.sun_offset_deg: {} curves need the autonomous case (the sun on the "
        "normal); the forced case loses stability in Neimark-Sacker points (follow neimark_sacker) or folds",
        options.follow));
  }
  if (run.autonomous && forced_type) {
    throw input_error(fmt::format(
        "simulation.imperfections.sun_offset_deg: {} curves need the forced case (the sun off the "
        "normal); with the sun on the normal the responses are equilibria and lose stability in Hopf points "
        "(follow hopf)",
        options.follow));
  }
  const auto hopf = std::find_if(run.bifurcations.begin(), run.bifurcations.end(),
                                 [&](const Bifurcation& b) { return b.type == options.follow; });
  if (hopf == run.bifurcations.end()) {
    std::vector<std::string> found;
    for (const Bifurcation& b : run.bifurcations) found.push_back(fmt::format("{} at {}", b.type, b.parameter));
    throw input_error(fmt::format("follow: no {} point on {} in {} from {} to {} (found: {})", options.follow,
                                  run.start, options.parameter, options.from, options.to,
                                  found.empty() ? std::string("none") : fmt::format("{}", fmt::join(found, ", "))));
  }
  BifurcationCurveResult r;
  r.parameter = options.parameter;
  r.parameter2 = options.parameter2;
  r.follow = options.follow;
  r.start = run.start;
  r.start_p1 = hopf->parameter;
  r.start_p2 = v2 ? *v2 : 0.5 * (*options.from2 + *options.to2);
  const double p1_min = std::min(options.from, options.to), p1_max = std::max(options.from, options.to);
  double p2_min = 0.0, p2_max = 0.0;
  if (options.from2) {
    p2_min = std::min(*options.from2, *options.to2);
    p2_max = std::max(*options.from2, *options.to2);
  } else {
    const double w = std::max(std::abs(*v2), 1.0);
    p2_min = *v2 - w;
    p2_max = *v2 + w;
  }
  r.forced = !run.autonomous;
  // The branch point just before the located one: the nodes the corrector starts from.
  const std::size_t before = hopf->point == 0 ? 0 : std::min(hopf->point - 1, run.points.size() - 1);
  const periodic::ForcedPlantAt2 forced_plant_at = [&](double a, double b) {
    return config.with(options.parameter, a).with(options.parameter2, b).spec().plant;
  };
  if (r.forced && options.follow == "fold") {
    periodic::CycleFoldCurveOptions fo =
        curve_options<periodic::CycleFoldCurveOptions>(p1_min, p1_max, p2_min, p2_max, options);
    r.cycle_fold_curve = periodic::continue_cycle_fold_curve(forced_plant_at, run.points[before].orbit.nodes,
                                                             r.start_p1, r.start_p2, fo);
  } else if (options.follow == "period_doubling") {
    periodic::PeriodDoublingCurveOptions po =
        curve_options<periodic::PeriodDoublingCurveOptions>(p1_min, p1_max, p2_min, p2_max, options);
    r.period_doubling_curve = periodic::continue_period_doubling_curve(forced_plant_at, run.points[before].orbit.nodes,
                                                                       r.start_p1, r.start_p2, po);
  } else if (forced_type) {
    periodic::NeimarkSackerCurveOptions no =
        curve_options<periodic::NeimarkSackerCurveOptions>(p1_min, p1_max, p2_min, p2_max, options);
    r.neimark_sacker_curve = periodic::continue_neimark_sacker_curve(forced_plant_at, run.points[before].orbit.nodes,
                                                                     r.start_p1, r.start_p2, no);
  } else {
    periodic::HopfCurveOptions ho = curve_options<periodic::HopfCurveOptions>(p1_min, p1_max, p2_min, p2_max, options);
    ho.type = options.follow == "fold"             ? periodic::CurveType::fold
              : options.follow == "branch_point"   ? periodic::CurveType::branch_point
              : options.follow == "nonsmooth_fold" ? periodic::CurveType::nonsmooth_fold
                                                   : periodic::CurveType::hopf;
    // The kink the one-parameter run's nonsmooth fold turned at (its `kink`: n.v, n.s, n.n_o).
    for (int k = 0; k < 3; ++k) {
      if (hopf->kink == periodic::kink_function_name(k)) ho.kink = k;
    }
    const periodic::PlantAt2 plant_at = [&](double a, double b) {
      const config::SimulationSpec spec = config.with(options.parameter, a).with(options.parameter2, b).spec();
      return periodic::PlantWithSpin{spec.plant, spin_of(spec)};
    };
    const Eigen::Vector3d near = run.points[std::min(hopf->point, run.points.size() - 1)].orbit.nodes.front().n_L;
    r.curve = periodic::continue_hopf_curve(plant_at, near, r.start_p1, r.start_p2, ho);
  }
  if (options.progress) options.progress(1000, 1000);
  return r;
}

const std::vector<periodic::Codim2Point>& curve_codim2(const BifurcationCurveResult& r) {
  if (r.follow == "neimark_sacker") return r.neimark_sacker_curve.codim2;
  if (r.follow == "period_doubling") return r.period_doubling_curve.codim2;
  return r.follow == "fold" && r.forced ? r.cycle_fold_curve.codim2 : r.curve.codim2;
}

const std::string& curve_stop_reason(const BifurcationCurveResult& r) {
  if (r.follow == "neimark_sacker") return r.neimark_sacker_curve.stop_reason;
  if (r.follow == "period_doubling") return r.period_doubling_curve.stop_reason;
  return r.follow == "fold" && r.forced ? r.cycle_fold_curve.stop_reason : r.curve.stop_reason;
}

}  // namespace sailcone
