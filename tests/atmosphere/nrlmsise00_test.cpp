// NRLMSISE-00 against the model's published test table: the 17 cases of the distribution's
// test driver (day 172, 29000 s UT, 400 km, 60 N, 70 W, 16 h LST, F10.7 = F10.7A = 150,
// Ap = 4, with one input changed per case; cases 16 and 17 use the 3-hour Ap history, all
// 100), and its "output type 1" table (He, O, N2, O2, Ar number densities [cm^-3], total
// mass density [g/cm^3], H, N, anomalous O [cm^-3], exospheric and local temperature [K]),
// printed to 7 significant digits. The reference numbers are the model authors' and its C
// release's, not this code's.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "sailcone/atmosphere/nrlmsise00.hpp"

namespace {

using sailcone::atmosphere::nrlmsise00;
using sailcone::atmosphere::Nrlmsise00Input;
using sailcone::atmosphere::Nrlmsise00Output;

constexpr double deg = std::numbers::pi / 180.0;

std::array<Nrlmsise00Input, 17> published_inputs() {
  std::array<Nrlmsise00Input, 17> in{};
  for (auto& c : in) c = {172, 29000.0, 400e3, 60.0 * deg, -70.0 * deg, 16.0, 150.0, 150.0, 4.0, std::nullopt};
  in[1].day_of_year = 81;
  in[2].ut_seconds = 75000.0;
  in[2].altitude = 1000e3;
  in[3].altitude = 100e3;
  in[10].altitude = 0.0;
  in[11].altitude = 10e3;
  in[12].altitude = 30e3;
  in[13].altitude = 50e3;
  in[14].altitude = 70e3;
  in[16].altitude = 100e3;
  in[4].latitude = 0.0;
  in[5].longitude = 0.0;
  in[6].local_solar_time = 4.0;
  in[7].f107a = 70.0;
  in[8].f107 = 180.0;
  in[9].ap = 40.0;
  std::array<double, 7> history{};
  history.fill(100.0);
  in[15].ap_history = history;
  in[16].ap_history = history;
  return in;
}

// He, O, N2, O2, Ar, rho, H, N, anomalous O, T_inf, T (the table's column order)
constexpr double published[17][11] = {
    {6.665177E+05, 1.138806E+08, 1.998211E+07, 4.022764E+05, 3.557465E+03, 4.074714E-15, 3.475312E+04, 4.095913E+06,
     2.667273E+04, 1.250540E+03, 1.241416E+03},
    {3.407293E+06, 1.586333E+08, 1.391117E+07, 3.262560E+05, 1.559618E+03, 5.001846E-15, 4.854208E+04, 4.380967E+06,
     6.956682E+03, 1.166754E+03, 1.161710E+03},
    {1.123767E+05, 6.934130E+04, 4.247105E+01, 1.322750E-01, 2.618848E-05, 2.756772E-18, 2.016750E+04, 5.741256E+03,
     2.374394E+04, 1.239892E+03, 1.239891E+03},
    {5.411554E+07, 1.918893E+11, 6.115826E+12, 1.225201E+12, 6.023212E+10, 3.584426E-10, 1.059880E+07, 2.615737E+05,
     2.819879E-42, 1.027318E+03, 2.068878E+02},
    {1.851122E+06, 1.476555E+08, 1.579356E+07, 2.633795E+05, 1.588781E+03, 4.809630E-15, 5.816167E+04, 5.478984E+06,
     1.264446E+03, 1.212396E+03, 1.208135E+03},
    {8.673095E+05, 1.278862E+08, 1.822577E+07, 2.922214E+05, 2.402962E+03, 4.355866E-15, 3.686389E+04, 3.897276E+06,
     2.667273E+04, 1.220146E+03, 1.212712E+03},
    {5.776251E+05, 6.979139E+07, 1.236814E+07, 2.492868E+05, 1.405739E+03, 2.470651E-15, 5.291986E+04, 1.069814E+06,
     2.667273E+04, 1.116385E+03, 1.112999E+03},
    {3.740304E+05, 4.782720E+07, 5.240380E+06, 1.759875E+05, 5.501649E+02, 1.571889E-15, 8.896776E+04, 1.979741E+06,
     9.121815E+03, 1.031247E+03, 1.024848E+03},
    {6.748339E+05, 1.245315E+08, 2.369010E+07, 4.911583E+05, 4.578781E+03, 4.564420E-15, 3.244595E+04, 5.370833E+06,
     2.667273E+04, 1.306052E+03, 1.293374E+03},
    {5.528601E+05, 1.198041E+08, 3.495798E+07, 9.339618E+05, 1.096255E+04, 4.974543E-15, 2.686428E+04, 4.889974E+06,
     2.805445E+04, 1.361868E+03, 1.347389E+03},
    {1.375488E+14, 0.000000E+00, 2.049687E+19, 5.498695E+18, 2.451733E+17, 1.261066E-03, 0.000000E+00, 0.000000E+00,
     0.000000E+00, 1.027318E+03, 2.814648E+02},
    {4.427443E+13, 0.000000E+00, 6.597567E+18, 1.769929E+18, 7.891680E+16, 4.059139E-04, 0.000000E+00, 0.000000E+00,
     0.000000E+00, 1.027318E+03, 2.274180E+02},
    {2.127829E+12, 0.000000E+00, 3.170791E+17, 8.506280E+16, 3.792741E+15, 1.950822E-05, 0.000000E+00, 0.000000E+00,
     0.000000E+00, 1.027318E+03, 2.374389E+02},
    {1.412184E+11, 0.000000E+00, 2.104370E+16, 5.645392E+15, 2.517142E+14, 1.294709E-06, 0.000000E+00, 0.000000E+00,
     0.000000E+00, 1.027318E+03, 2.795551E+02},
    {1.254884E+10, 0.000000E+00, 1.874533E+15, 4.923051E+14, 2.239685E+13, 1.147668E-07, 0.000000E+00, 0.000000E+00,
     0.000000E+00, 1.027318E+03, 2.190732E+02},
    {5.196477E+05, 1.274494E+08, 4.850450E+07, 1.720838E+06, 2.354487E+04, 5.881940E-15, 2.500078E+04, 6.279210E+06,
     2.667273E+04, 1.426412E+03, 1.408608E+03},
    {4.260860E+07, 1.241342E+11, 4.929562E+12, 1.048407E+12, 4.993465E+10, 2.914304E-10, 8.831229E+06, 2.252516E+05,
     2.415246E-42, 1.027318E+03, 1.934071E+02},
};

/// The row in the table's units and order.
std::array<double, 11> in_table_units(const Nrlmsise00Output& o) {
  return {o.he * 1e-6,           o.o * 1e-6, o.n2 * 1e-6, o.o2 * 1e-6,          o.ar * 1e-6,
          o.mass_density * 1e-3, o.h * 1e-6, o.n * 1e-6,  o.anomalous_o * 1e-6, o.exospheric_temperature,
          o.temperature};
}

/// Half a unit in the 7th significant digit the table prints (%E), plus one more in the last
/// place for the rounding of the table itself: |x - ref| <= 1e-6 |ref| (the 2.8e-42 anomalous
/// O of case 4 included: the C release prints it, the Fortran prints 0; both are zero for drag).
void expect_printed(double got, double ref, int row, int col) {
  if (ref == 0.0) {
    EXPECT_EQ(got, 0.0) << "case " << row + 1 << " column " << col;
  } else {
    EXPECT_NEAR(got, ref, 1e-6 * std::abs(ref)) << "case " << row + 1 << " column " << col;
  }
}

TEST(Nrlmsise00, EveryPublishedCaseAndOutputToThePrintedDigits) {
  const auto inputs = published_inputs();
  for (int i = 0; i < 17; ++i) {
    const auto row = in_table_units(nrlmsise00(inputs[static_cast<std::size_t>(i)]));
    for (int j = 0; j < 11; ++j) expect_printed(row[static_cast<std::size_t>(j)], published[i][j], i, j);
  }
}

TEST(Nrlmsise00, DragDensityAddsTheAnomalousOxygen) {
  // The model's GTD7D: rho_drag = rho + 16 amu n(anomalous O); at 1000 km (case 3) a fifth of it.
  const auto in = published_inputs()[2];
  const auto o = nrlmsise00(in);
  EXPECT_NEAR(o.drag_density - o.mass_density, 1.66e-27 * 16.0 * o.anomalous_o, 1e-12 * o.drag_density);
  EXPECT_GT(o.drag_density, 1.2 * o.mass_density);
}

/// Continuity on a fine grid: each step of log(density) against its neighbours'. On a smooth
/// (or merely kinked) profile a step is never several times both neighbours; a seam is.
/// Returns the worst excess |step_k| - 3 max(|step_k-1|, |step_k+1|), which is <= 0 when continuous.
template <class F>
double worst_seam(F density_at, double from, double to, int steps) {
  std::vector<double> dlog;
  double prev = std::log(density_at(from));
  for (int k = 1; k <= steps; ++k) {
    const double x = from + (to - from) * k / steps;
    const double l = std::log(density_at(x));
    dlog.push_back(l - prev);
    prev = l;
  }
  double worst = -1.0;
  for (std::size_t k = 1; k + 1 < dlog.size(); ++k) {
    const double around = std::max(std::abs(dlog[k - 1]), std::abs(dlog[k + 1]));
    worst = std::max(worst, std::abs(dlog[k]) - 3.0 * around - 1e-9);
  }
  return worst;
}

TEST(Nrlmsise00, DensityIsContinuousInAltitudeAndInEachInput) {
  // No seam anywhere: at a layer boundary (32.5, 72.5, 120 km), a branch of the mixing
  // (160-450 km) or of the activity function a step would stand far above its neighbours.
  // 0-1000 km in 50 m steps crosses every layer; each other input over its range in 2000 steps.
  Nrlmsise00Input base{172, 29000.0, 400e3, 60.0 * deg, -70.0 * deg, 16.0, 150.0, 150.0, 4.0, std::nullopt};
  auto vary = [&](auto set) {
    return [=](double x) {
      Nrlmsise00Input in = base;
      set(in, x);
      return nrlmsise00(in).drag_density;
    };
  };
  EXPECT_LT(worst_seam(vary([](Nrlmsise00Input& in, double x) { in.altitude = x; }), 0.0, 1000e3, 20000), 0.0);
  EXPECT_LT(worst_seam(vary([](Nrlmsise00Input& in, double x) { in.latitude = x; }), -90 * deg, 90 * deg, 2000), 0.0);
  EXPECT_LT(worst_seam(vary([](Nrlmsise00Input& in, double x) { in.longitude = x; }), -180 * deg, 180 * deg, 2000),
            0.0);
  EXPECT_LT(worst_seam(vary([](Nrlmsise00Input& in, double x) { in.local_solar_time = x; }), 0.0, 24.0, 2000), 0.0);
  EXPECT_LT(worst_seam(vary([](Nrlmsise00Input& in, double x) { in.ut_seconds = x; }), 0.0, 86400.0, 2000), 0.0);
  EXPECT_LT(worst_seam(vary([](Nrlmsise00Input& in, double x) { in.f107 = x; }), 60.0, 300.0, 2000), 0.0);
  EXPECT_LT(worst_seam(vary([](Nrlmsise00Input& in, double x) { in.f107a = x; }), 60.0, 300.0, 2000), 0.0);
  EXPECT_LT(worst_seam(vary([](Nrlmsise00Input& in, double x) { in.ap = x; }), 0.0, 400.0, 2000), 0.0);
  // across the year (the day is an integer input: steps of one day, a bound on the seasonal slope)
  EXPECT_LT(worst_seam(vary([](Nrlmsise00Input& in, double x) { in.day_of_year = static_cast<int>(x); }), 1, 365, 364),
            0.0);
}

TEST(Nrlmsise00, DensityFallsWithAltitudeAndRisesWithSolarFlux) {
  Nrlmsise00Input in{172, 29000.0, 700e3, 0.0, 0.0, 12.0, 150.0, 150.0, 15.0, std::nullopt};
  const double mean = nrlmsise00(in).drag_density;
  in.altitude = 800e3;
  EXPECT_LT(nrlmsise00(in).drag_density, mean);
  in.altitude = 700e3;
  in.f107 = in.f107a = 250.0;
  const double high = nrlmsise00(in).drag_density;
  in.f107 = in.f107a = 65.0;
  const double low = nrlmsise00(in).drag_density;
  // the order of magnitude between solar minimum and maximum at 700 km that the issue is about
  EXPECT_GT(high / low, 10.0);
}

}  // namespace
