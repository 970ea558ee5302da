// The uncertainty box in physical terms (config::parse_uncertainty_box): each point maps to the
// six parameters through the one design model; the coefficient form's crossing of I_n = 2 I_T
// is intersected, not refused; non-physical boxes are refused with the key, range and value.
#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/case_config.hpp"
#include "sailcone/config/uncertainty_config.hpp"
#include "sailcone/control/min_gain.hpp"
#include "sailcone/control/robust_gain.hpp"
#include "sailcone/model/coefficients.hpp"

namespace sailcone::config {
namespace {

using nlohmann::json;

constexpr double paper_spin = -1.036e-3;  // any commanded spin [rad/s]: carried through

std::string box_error(const std::string& text) {
  try {
    (void)parse_uncertainty_box(json::parse(text), default_case(), paper_spin);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

/// Bit for bit: the box's parameters at a point are the coefficients k (and the spin).
void expect_parameters_are(const std::optional<std::array<double, 6>>& p, const model::Coefficients& k, double spin) {
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ((*p)[0], k.tau_am);
  EXPECT_EQ((*p)[1], k.tau_sm);
  EXPECT_EQ((*p)[2], k.inertia_normal);
  EXPECT_EQ((*p)[3], k.inertia_transverse);
  EXPECT_EQ((*p)[4], k.orbit_rate);
  EXPECT_EQ((*p)[5], spin);
}

/// The paper's design with its density from NRLMSISE-00 at mean activity.
Case msis_case() {
  json c = json::parse(embedded_default_config());
  c["environment"].erase("density");
  c["environment"]["atmosphere"] = "nrlmsise00";
  c["environment"]["solar_activity"] = {{"level", "mean"}};
  return parse_case(c, "msis");
}

TEST(PhysicalUncertainty, ZeroWidthBoxIsTheNominalCaseBitForBit) {
  // Every physical key at width 0: the same code path as the single case, so the same bits.
  const Case c = msis_case();
  const auto box = parse_uncertainty_box(json::parse(R"({"sailcraft": {"cm_offset": {"relative": 0},
      "specular_fraction": {"relative": 0}, "drag_coefficient": {"relative": 0}, "sail_mass": {"relative": 0},
      "bus_mass": {"relative": 0}, "sail_area": {"relative": 0}},
      "environment": {"solar_activity": {"min": "mean", "max": "mean"}}})"),
                                         c, paper_spin);
  ASSERT_EQ(box.dimensions(), 7u);
  const model::Coefficients& k = c.coefficients;
  for (const auto& x : {box.nominal, box.lower, box.upper}) expect_parameters_are(box.to_parameters(x), k, paper_spin);
  EXPECT_TRUE(box.region_note.empty());
}

TEST(PhysicalUncertainty, APointIsTheDesignModelAtThatPoint) {
  // A physical point's coefficients are coefficients_from_design of the design moved there.
  const Case c = default_case();
  const auto box = parse_uncertainty_box(json::parse(R"({"sailcraft": {"cm_offset": {"min": 0.08, "max": 0.11},
      "sail_mass": {"relative": 0.1}}, "environment": {"density": {"relative": 0.5}}})"),
                                         c, paper_spin);
  const std::vector<double> x{0.1, 1.6, 3e-14};
  model::Design d = *c.design;
  d.sailcraft.cm_offset = 0.1;
  d.sailcraft.sail_mass = 1.6;
  d.environment.density = 3e-14;
  // tau_am of Eq. (17) and tau_sm of Eq. (19) of the moved design, its inertias, its orbit rate
  expect_parameters_are(box.to_parameters(x), model::coefficients_from_design(d), paper_spin);
}

TEST(PhysicalUncertainty, FivePercentInertiaBoxIsAcceptedAndItsPointsArePhysical) {
  // The paper example has I_n / I_T = 1.988: a +-5 % box on both inertias crosses I_n = 2 I_T.
  // Once refused, now the search runs over the rigid bodies inside it, and says so.
  for (const std::string text :
       {R"({"inertia_normal": {"relative": 0.05}, "inertia_transverse": {"relative": 0.05}})",
        R"({"sailcraft": {"inertia_normal": {"relative": 0.05}, "inertia_transverse": {"relative": 0.05}}})"}) {
    const auto box = parse_uncertainty_box(json::parse(text), default_case(), paper_spin);
    EXPECT_NE(box.region_note.find("I_n <= 2 I_T"), std::string::npos) << text;
    // which dimensions hold I_n and I_T (the coefficient form has all six)
    const std::size_t in = box.dimensions() == 6 ? 2 : 0, it = box.dimensions() == 6 ? 3 : 1;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int inside = 0, outside = 0;
    for (int n = 0; n < 2000; ++n) {
      std::vector<double> x(box.dimensions());
      for (std::size_t i = 0; i < x.size(); ++i) x[i] = box.lower[i] + u(rng) * (box.upper[i] - box.lower[i]);
      const auto p = box.to_parameters(x);
      if (!p) {
        ++outside;
        EXPECT_GT(x[in], 2.0 * x[it]);  // refused exactly where no rigid body exists
        continue;
      }
      ++inside;
      EXPECT_LE((*p)[2], 2.0 * (*p)[3]);
    }
    EXPECT_GT(inside, 0);
    EXPECT_GT(outside, 0);
  }
}

TEST(PhysicalUncertainty, RobustGainOverTheInertiaBoxIsFound) {
  const Case c = default_case();
  control::TargetSpec s;
  s.type = equilibria::EquilibriumType::iii_a_2;
  s.beta = 0.524;
  const auto t = control::resolve_target(c.coefficients, c.sun, s);
  const auto box = parse_uncertainty_box(
      json::parse(R"({"inertia_normal": {"relative": 0.05}, "inertia_transverse": {"relative": 0.05}})"), c, t.omega_n);
  control::RobustGainOptions opt;
  opt.pointing_tolerance = 5.0 * std::acos(-1.0) / 180.0;
  const auto r =
      control::robust_min_gain(box, c.sun, t.n_L, control::min_gain(c.coefficients, c.sun, t, 3e-3).k_min, opt);
  ASSERT_TRUE(r.found);
  EXPECT_LE(r.sampled_max_violation, 0.0);
  EXPECT_GT(r.samples_outside_region, 0u);
  EXPECT_LE(r.worst[2], 2.0 * r.worst[3]);
}

TEST(PhysicalUncertainty, PlausibleOneDimensionalAndEmptyBoxesAnswer) {
  // Issue 32 item 10: these once ended in NLopt's INVALID_ARGS: the global search's best point
  // lay a rounding outside the unit cube (a start the local method refuses), a box of one
  // dimension went to BOBYQA (two at least), and an empty group had no dimension at all.
  const Case c = default_case();
  control::TargetSpec s;
  s.type = equilibria::EquilibriumType::iii_a_2;
  s.beta = 0.524;
  const auto t = control::resolve_target(c.coefficients, c.sun, s);
  const double k_nominal = control::min_gain(c.coefficients, c.sun, t, 3e-3).k_min;
  control::RobustGainOptions opt;
  opt.pointing_tolerance = 5.0 * std::acos(-1.0) / 180.0;
  for (const char* text : {R"({"sailcraft": {"sail_mass": {"relative": 0.5}}})",
                           R"({"sailcraft": {"specular_fraction": {"min": 0, "max": 1}}})",
                           R"({"environment": {"density": {"min": 1e-14, "max": 1e-12}}})", R"({"sailcraft": {}})",
                           R"({"sailcraft": {"sail_mass": {"relative": 0.5}, "bus_mass": {"relative": 0.5}}})"}) {
    const auto box = parse_uncertainty_box(json::parse(text), c, t.omega_n);
    const auto r = control::robust_min_gain(box, c.sun, t.n_L, k_nominal, opt);
    EXPECT_TRUE(r.found) << text;
    EXPECT_LE(r.sampled_max_violation, 0.0) << text;  // 4000 independent samples confirm it
    EXPECT_GE(r.k_robust, k_nominal) << text;
  }
}

TEST(PhysicalUncertainty, ABoxReadForManyCasesChecksItsNominalWhereItIsUsed) {
  // Issue 32 item 3: a season's box was checked against the epoch's activity only, a trade's
  // against the base design's value of a swept key. Read once with NominalCheck::skipped, an
  // absolute box that does not hold this case's value passes (each date or point checks its own);
  // a structural fault is still refused; read for one case, the nominal must be inside.
  const Case c = msis_case();  // mean activity: F10.7 = 140 sfu
  const json low = json::parse(R"({"environment": {"solar_activity": {"min": 60, "max": 100}},
                                   "sailcraft": {"cm_offset": {"min": 0.2, "max": 0.3}}})");
  EXPECT_NO_THROW((void)parse_uncertainty_box(low, c, paper_spin, NominalCheck::skipped));
  try {
    (void)parse_uncertainty_box(low, c, paper_spin);
    FAIL() << "a box without the case's value was accepted for that case";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("must contain the nominal"), std::string::npos) << e.what();
  }
  const json reversed = json::parse(R"({"environment": {"solar_activity": {"min": 150, "max": 100}}})");
  EXPECT_THROW((void)parse_uncertainty_box(reversed, c, paper_spin, NominalCheck::skipped), std::invalid_argument);
  const json unphysical = json::parse(R"({"sailcraft": {"sail_mass": {"min": -1, "max": 2}}})");
  EXPECT_THROW((void)parse_uncertainty_box(unphysical, c, paper_spin, NominalCheck::skipped), std::invalid_argument);
}

TEST(PhysicalUncertainty, SolarActivityMovesTheDensityThroughNrlmsise00) {
  const Case c = msis_case();
  const auto box = parse_uncertainty_box(
      json::parse(R"({"environment": {"solar_activity": {"min": "minimum", "max": "maximum"}}})"), c, paper_spin);
  ASSERT_EQ(box.dimensions(), 1u);
  EXPECT_EQ(box.lower[0], 65.0);
  EXPECT_EQ(box.upper[0], 250.0);
  EXPECT_EQ(box.nominal[0], 140.0);
  // tau_am is linear in rho (Eq. 17): the ends are the minimum and maximum levels' orbit averages.
  const double lo = (*box.to_parameters({65.0}))[0], hi = (*box.to_parameters({250.0}))[0];
  EXPECT_GT(hi / lo, 20.0);
  EXPECT_EQ((*box.to_parameters({140.0}))[0], c.coefficients.tau_am);
  // continuity through the nominal and monotone in the flux
  double prev = 0.0;
  for (double f = 65.0; f <= 250.0; f += 1.0) {
    const double tau = (*box.to_parameters({f}))[0];
    EXPECT_GT(tau, prev);
    prev = tau;
  }
  const auto derived = box.derived({250.0});
  EXPECT_EQ(derived.back().first, "density");
  EXPECT_NEAR(derived[2].second, 45.0, 1e-12);  // Ap at the maximum level
}

TEST(PhysicalUncertainty, NonPhysicalBoxesAreRefused) {
  EXPECT_EQ(
      box_error(R"({"sailcraft": {"sail_mass": {"min": -0.1, "max": 2.0}}})"),
      "uncertainty.sailcraft.sail_mass: the box [-0.1, 2] kg holds a non-physical body: must stay > 0 kg, got min -0.1");
  EXPECT_EQ(
      box_error(R"({"sailcraft": {"specular_fraction": {"min": 0.4, "max": 1.2}}})"),
      "uncertainty.sailcraft.specular_fraction: the box [0.4, 1.2] holds a non-physical body: must stay in [0, 1], got max 1.2");
  EXPECT_EQ(box_error(R"({"sailcraft": {"cm_offset": {"min": 0.1, "max": 0.2}}})"),
            "uncertainty.sailcraft.cm_offset: the box [0.1, 0.2] m must contain the nominal value 0.095");
  EXPECT_EQ(box_error(R"({"sailcraft": {"cm_ofset": {"relative": 0.1}}})"),
            "uncertainty.sailcraft.cm_ofset: unknown key; did you mean 'cm_offset'?");
  EXPECT_EQ(box_error(R"({"environment": {"solar_activity": {"min": "minimum", "max": "maximum"}}})"),
            "uncertainty.environment.solar_activity: needs the case's density from the \"nrlmsise00\" atmosphere "
            "(environment.atmosphere and environment.solar_activity, no explicit environment.density)");
  EXPECT_EQ(box_error(R"({"environment": {"density": {"relative": 1.5}}})"),
            "uncertainty.environment.density.relative: must be in [0, 1), got 1.5");
  try {
    (void)parse_uncertainty_box(json::parse(R"({"environment": {"solar_activity": {"min": 20, "max": 250}}})"),
                                msis_case(), paper_spin);
    ADD_FAILURE() << "an F10.7 of 20 sfu was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(
        e.what(),
        "uncertainty.environment.solar_activity.min: must be in [50, 400] sfu (the model's range here), got 20");
  }
  // physical keys on a case given by its coefficients
  json coef =
      json::parse(R"({"coefficients": {"tau_am": 1e-5, "tau_sm": 1e-5, "inertia_normal": 10, "inertia_transverse": 6,
                             "orbit_rate": 1e-3}})");
  try {
    (void)parse_uncertainty_box(json::parse(R"({"sailcraft": {"cm_offset": {"relative": 0.1}}})"),
                                parse_case(coef, "c"), 1e-3);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("physical keys need its physical form"), std::string::npos);
  }
}

TEST(PhysicalUncertainty, ABoxWhoseCornerOverflowsTheBodyNamesTheBoxKeys) {
  // Issue 32 item 16: a cm_offset box to 1e308 reported "inertia_transverse is inf", a derived
  // quantity the user never wrote (and min-gain searched up to k_n = 1.8e13 over a box whose
  // corner gives tau_am = inf). The corner that breaks is named by the box's own keys.
  try {
    (void)parse_uncertainty_box(json::parse(R"({"sailcraft": {"cm_offset": {"min": 0, "max": 1e308}}})"),
                                default_case(), paper_spin);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("uncertainty: the box's corner at sailcraft.cm_offset = 1e+308 is not a body (", 0), 0u) << m;
    EXPECT_NE(m.find("narrow the box"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace sailcone::config
