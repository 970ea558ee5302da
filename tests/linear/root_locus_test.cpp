// The root locus (linear/root_locus) against the rest of the tool, which shares no code
// with it:
//  * potential gain: the crossing through 0 is the closed-form k_min of Sec. V.C
//    (control/controlled_margins: Eqs. 57-64 shifted by k_n) for III.A.2+ at beta = 30 deg,
//    to 1e-6 relative;
//  * damping gain, Fig. 7 with the torque rotated -6 deg: the Hopf crossing is where
//    `min-damping` (continuation of the periodic engine, Floquet multipliers) loses the target.
#include "sailcone/linear/root_locus.hpp"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/api/linear_analysis.hpp"
#include "sailcone/api/min_damping.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/config/simulation_document.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/control/controlled_margins.hpp"
#include "sailcone/control/min_gain.hpp"
#include "support/paper_reference.hpp"

namespace sailcone::linear {
namespace {

TEST(RootLocus, ThePotentialGainCrossingIsTheClosedFormMinimumGain) {
  const model::Coefficients k = test::paper_coefficients();
  control::TargetSpec spec;
  spec.type = equilibria::EquilibriumType::iii_a_2;
  spec.cos_beta_sign = +1;
  spec.beta = 30.0 * constants::rad_per_deg;
  const control::Target t = control::resolve_target(k, model::SunDirection::orbit_normal, spec);
  ASSERT_TRUE(t.closed);
  const double k_min = control::closed_form_min_gain(k, *t.closed).k_min;
  ASSERT_GT(k_min, 0.0);
  sim::Plant p;
  p.coefficients = k;
  p.inertia_C = sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse);
  p.controls.damping_gain = 3e-3;
  p.controls.potential_gain = 1e-4;
  p.controls.target_L = t.n_L;
  RootLocusOptions o;
  o.gain = Gain::potential_gain;
  o.from = 1e-7;
  o.to = 1e-4;
  o.points = 60;
  const RootLocus r = root_locus(p, OperatingPoint{t.n_L, t.omega_n, {}}, o);
  EXPECT_TRUE(r.end_reason.empty()) << r.end_reason;
  ASSERT_EQ(r.crossings.size(), 1u);
  EXPECT_EQ(r.crossings.front().kind, "real");
  EXPECT_TRUE(r.crossings.front().stabilizing());
  EXPECT_NEAR(r.crossings.front().gain, k_min, 1e-6 * k_min);
  // The target is the control potential's centre: it does not move with the gain.
  for (const LocusPoint& x : r.points) EXPECT_LT((x.n_L - t.n_L).norm(), 1e-9);
}

TEST(RootLocus, TheDampingGainHopfCrossingIsMinDampingsPoint) {
  std::ifstream in(std::string(SAILCONE_SOURCE_DIR) + "/analysis/fig7-potential-control.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["simulation"]["imperfections"] = {{"misalign_rotation_deg", -6.0}};
  const MinDampingResult md = minimum_damping_gain(config::SimulationDocument(j, "fig7 -6"), {});
  ASSERT_EQ(md.points.size(), 1u);
  ASSERT_TRUE(md.points.front().damping_gain_min);
  const double ref = *md.points.front().damping_gain_min;
  const config::SimulationSpec spec = config::parse_simulation(j, "fig7 -6");
  RootLocusRequest q;
  q.locus.gain = Gain::damping_gain;
  q.locus.from = 1e-3;
  q.locus.to = 3e-2;
  q.locus.points = 40;
  q.target = "III.A.2+";
  const RootLocusAnalysis r = sailcone::root_locus(spec, q);
  ASSERT_EQ(r.locus.crossings.size(), 1u);
  const Crossing& c = r.locus.crossings.front();
  EXPECT_EQ(c.kind, "hopf");
  EXPECT_TRUE(c.stabilizing());
  EXPECT_GT(c.frequency, 0.0);
  EXPECT_NEAR(c.gain, ref, 1e-6 * ref);
}

TEST(RootLocus, BadOptionsAreRefusedNamingThem) {
  RootLocusOptions o;
  o.from = 0.0;
  o.to = 1.0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o.from = 2.0;
  try {
    o.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("to:", 0), 0u) << e.what();
  }
  try {
    (void)parse_gain("damping", "gain");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("damping_gain, potential_gain, spin_gain"), std::string::npos);
  }
}

}  // namespace
}  // namespace sailcone::linear
