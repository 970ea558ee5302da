#include "sailcone/atmosphere/nrlmsise00.hpp"

#include <array>
#include <cmath>

#include "nrlmsise00_coefficients.hpp"

// The model is defined by its published equations and coefficients, including its own
// rounded constants (degrees to radians 1.74533e-2, day-of-year to radians 1.72142e-2, ...);
// they are kept as the model has them, since the coefficients were fitted with them.
// Everything is evaluated in the model's native units (km, K, cm^-3, g/cm^3).

namespace sailcone::atmosphere {

namespace {

namespace c = nrlmsise00_data;

constexpr double deg_to_rad = 1.74533e-2;  // the model's value
constexpr double day_to_rad = 1.72142e-2;  // 2 pi / 365.
constexpr double hour_to_rad = 0.2618;     // 2 pi / 24
constexpr double sec_to_rad = 7.2722e-5;   // 2 pi / 86400
constexpr double gas_constant = 831.4;     // [erg / (g K)] / 1e4 scaled as in the model
constexpr double amu_grams = 1.66e-24;     // the model's atomic mass unit [g]

/// One evaluation's state: the inputs in model units, the harmonics shared by every G(L)
/// expansion, and the temperature nodes the thermosphere hands to the middle atmosphere.
struct Evaluation {
  // inputs
  double doy, sec, alt, lat, lon, lst, f107a, f107, ap;
  bool storm_form;
  std::array<double, 7> aph{};
  // gravity at the latitude and the effective Earth radius [cm/s^2], [km]
  double gsurf = 0.0, re = 0.0;
  // associated Legendre functions P_l^m(sin lat) as plg[m][l]
  double plg[4][9]{};
  double ctloc = 0, stloc = 0, c2tloc = 0, s2tloc = 0, c3tloc = 0, s3tloc = 0;
  double cos_lon = 0, sin_lon = 0;
  double dfa = 0.0;  // F10.7A - 150
  // The geomagnetic activity function of the latest G(L) evaluation (the model's apdf and
  // apt[0]): each expansion recomputes it with its own coefficients and the lower-atmosphere
  // expansions use the latest one, so the order of evaluation is part of the model.
  double apdf = 0.0, apt0 = 0.0;
  // temperature nodes and end gradients: lower thermosphere (tn1), mesosphere (tn2),
  // stratosphere/troposphere (tn3)
  double tn1[5]{}, tgn1[2]{}, tn2[4]{}, tgn2[2]{}, tn3[5]{}, tgn3[2]{};
  double dm28 = 0.0;  // mixed N2 density at the thermosphere's base, for the layers below
  // The lower-thermosphere spline depends on the profile's (T_inf, T_lb) only, not on the
  // species: built once per pair (two pairs occur, the main one and the hot oxygen's).
  struct LowerSpline {
    bool built = false;
    double tinf = 0.0, tlb = 0.0;
    double xs[5]{}, ys[5]{}, y2[5]{};
    double z1 = 0.0, t1 = 0.0, zgdif = 0.0;
  };
  LowerSpline lower_spline[2];
};

void gravity_and_radius(Evaluation& e) {
  const double c2 = std::cos(2.0 * deg_to_rad * e.lat);
  e.gsurf = 980.616 * (1.0 - 0.0026373 * c2);
  e.re = 2.0 * e.gsurf / (3.085462e-6 + 2.27e-9 * c2) * 1.0e-5;
}

void harmonics(Evaluation& e) {
  const double cl = std::sin(e.lat * deg_to_rad);
  const double sl = std::cos(e.lat * deg_to_rad);
  const double c2 = cl * cl, c4 = c2 * c2, s2 = sl * sl;
  auto& p = e.plg;
  p[0][1] = cl;
  p[0][2] = 0.5 * (3.0 * c2 - 1.0);
  p[0][3] = 0.5 * (5.0 * cl * c2 - 3.0 * cl);
  p[0][4] = (35.0 * c4 - 30.0 * c2 + 3.0) / 8.0;
  p[0][5] = (63.0 * c2 * c2 * cl - 70.0 * c2 * cl + 15.0 * cl) / 8.0;
  p[0][6] = (11.0 * cl * p[0][5] - 5.0 * p[0][4]) / 6.0;
  p[1][1] = sl;
  p[1][2] = 3.0 * cl * sl;
  p[1][3] = 1.5 * (5.0 * c2 - 1.0) * sl;
  p[1][4] = 2.5 * (7.0 * c2 * cl - 3.0 * cl) * sl;
  p[1][5] = 1.875 * (21.0 * c4 - 14.0 * c2 + 1.0) * sl;
  p[1][6] = (11.0 * cl * p[1][5] - 6.0 * p[1][4]) / 5.0;
  p[2][2] = 3.0 * s2;
  p[2][3] = 15.0 * s2 * cl;
  p[2][4] = 7.5 * (7.0 * c2 - 1.0) * s2;
  p[2][5] = 3.0 * cl * p[2][4] - 2.0 * p[2][3];
  p[2][6] = (11.0 * cl * p[2][5] - 7.0 * p[2][4]) / 4.0;
  p[2][7] = (13.0 * cl * p[2][6] - 8.0 * p[2][5]) / 5.0;
  p[3][3] = 15.0 * s2 * sl;
  p[3][4] = 105.0 * s2 * sl * cl;
  p[3][5] = (9.0 * cl * p[3][4] - 7.0 * p[3][3]) / 2.0;
  p[3][6] = (11.0 * cl * p[3][5] - 8.0 * p[3][4]) / 3.0;
  e.stloc = std::sin(hour_to_rad * e.lst);
  e.ctloc = std::cos(hour_to_rad * e.lst);
  e.s2tloc = std::sin(2.0 * hour_to_rad * e.lst);
  e.c2tloc = std::cos(2.0 * hour_to_rad * e.lst);
  e.s3tloc = std::sin(3.0 * hour_to_rad * e.lst);
  e.c3tloc = std::cos(3.0 * hour_to_rad * e.lst);
  e.cos_lon = std::cos(deg_to_rad * e.lon);
  e.sin_lon = std::sin(deg_to_rad * e.lon);
  e.dfa = e.f107a - 150.0;
}

// ---- the storm-time (3-hour Ap history) activity function, Picone et al. Eq. A24 ----
double g0(double a, const double* p, double p24) {
  return a - 4.0 +
         (p[25] - 1.0) * (a - 4.0 + (std::exp(-std::sqrt(p24 * p24) * (a - 4.0)) - 1.0) / std::sqrt(p24 * p24));
}
double sumex(double ex) {
  return 1.0 + (1.0 - std::pow(ex, 19.0)) / (1.0 - ex) * std::pow(ex, 0.5);
}
double sg0(double ex, const double* p, double p24, const std::array<double, 7>& ap) {
  return (g0(ap[1], p, p24) +
          (g0(ap[2], p, p24) * ex + g0(ap[3], p, p24) * ex * ex + g0(ap[4], p, p24) * std::pow(ex, 3.0) +
           (g0(ap[5], p, p24) * std::pow(ex, 4.0) + g0(ap[6], p, p24) * std::pow(ex, 12.0)) *
               (1.0 - std::pow(ex, 8.0)) / (1.0 - ex))) /
         sumex(ex);
}

/// The annual and semiannual phases of a parameter set: cos of the day against its phase days
/// p[31], p[17] (semiannual), p[13], p[38] (semiannual).
std::array<double, 4> seasonal_phases(const Evaluation& e, const double* p) {
  return {std::cos(day_to_rad * (e.doy - p[31])), std::cos(2.0 * day_to_rad * (e.doy - p[17])),
          std::cos(day_to_rad * (e.doy - p[13])), std::cos(2.0 * day_to_rad * (e.doy - p[38]))};
}

/// The upper-thermosphere variation G(L) of one parameter set p (the model's GLOBE7).
double variation_upper(Evaluation& e, const double* p) {
  const auto& plg = e.plg;
  double t[14]{};
  const auto [cd32, cd18, cd14, cd39] = seasonal_phases(e, p);

  // F10.7
  const double df = e.f107 - e.f107a;
  const double dfa = e.dfa;
  t[0] = p[19] * df * (1.0 + p[59] * dfa) + p[20] * df * df + p[21] * dfa + p[29] * std::pow(dfa, 2.0);
  const double f1 = 1.0 + (p[47] * dfa + p[19] * df + p[20] * df * df);
  const double f2 = 1.0 + (p[49] * dfa + p[19] * df + p[20] * df * df);
  // time independent
  t[1] = (p[1] * plg[0][2] + p[2] * plg[0][4] + p[22] * plg[0][6]) + (p[14] * plg[0][2]) * dfa + p[26] * plg[0][1];
  // symmetric annual and semiannual, asymmetric annual and semiannual
  t[2] = p[18] * cd32;
  t[3] = (p[15] + p[16] * plg[0][2]) * cd18;
  t[4] = f1 * (p[9] * plg[0][1] + p[10] * plg[0][3]) * cd14;
  t[5] = p[37] * plg[0][1] * cd39;
  // diurnal, semidiurnal, terdiurnal
  {
    const double t71 = (p[11] * plg[1][2]) * cd14;
    const double t72 = (p[12] * plg[1][2]) * cd14;
    t[6] = f2 * ((p[3] * plg[1][1] + p[4] * plg[1][3] + p[27] * plg[1][5] + t71) * e.ctloc +
                 (p[6] * plg[1][1] + p[7] * plg[1][3] + p[28] * plg[1][5] + t72) * e.stloc);
  }
  {
    const double t81 = (p[23] * plg[2][3] + p[35] * plg[2][5]) * cd14;
    const double t82 = (p[33] * plg[2][3] + p[36] * plg[2][5]) * cd14;
    t[7] = f2 * ((p[5] * plg[2][2] + p[41] * plg[2][4] + t81) * e.c2tloc +
                 (p[8] * plg[2][2] + p[42] * plg[2][4] + t82) * e.s2tloc);
  }
  t[13] = f2 * ((p[39] * plg[3][3] + (p[93] * plg[3][4] + p[46] * plg[3][6]) * cd14) * e.s3tloc +
                (p[40] * plg[3][3] + (p[94] * plg[3][4] + p[48] * plg[3][6]) * cd14) * e.c3tloc);
  // geomagnetic activity
  if (e.storm_form) {
    if (p[51] != 0.0) {
      double exp1 = std::exp(-10800.0 * std::sqrt(p[51] * p[51]) / (1.0 + p[138] * (45.0 - std::sqrt(e.lat * e.lat))));
      if (exp1 > 0.99999) exp1 = 0.99999;
      const double p24 = p[24] < 1.0e-4 ? 1.0e-4 : p[24];
      e.apt0 = sg0(exp1, p, p24, e.aph);
      t[8] = e.apt0 * (p[50] + p[96] * plg[0][2] + p[54] * plg[0][4] +
                       (p[125] * plg[0][1] + p[126] * plg[0][3] + p[127] * plg[0][5]) * cd14 +
                       (p[128] * plg[1][1] + p[129] * plg[1][3] + p[130] * plg[1][5]) *
                           std::cos(hour_to_rad * (e.lst - p[131])));
    }
  } else {
    const double apd = e.ap - 4.0;
    const double p44 = p[43] < 0.0 ? 1.0e-5 : p[43];
    const double p45 = p[44];
    e.apdf = apd + (p45 - 1.0) * (apd + (std::exp(-p44 * apd) - 1.0) / p44);
    t[8] = e.apdf *
           (p[32] + p[45] * plg[0][2] + p[34] * plg[0][4] +
            (p[100] * plg[0][1] + p[101] * plg[0][3] + p[102] * plg[0][5]) * cd14 +
            (p[121] * plg[1][1] + p[122] * plg[1][3] + p[123] * plg[1][5]) * std::cos(hour_to_rad * (e.lst - p[124])));
  }
  // longitude, universal time, and their mixed terms with activity
  t[10] = (1.0 + p[80] * dfa) *
          ((p[64] * plg[1][2] + p[65] * plg[1][4] + p[66] * plg[1][6] + p[103] * plg[1][1] + p[104] * plg[1][3] +
            p[105] * plg[1][5] + (p[109] * plg[1][1] + p[110] * plg[1][3] + p[111] * plg[1][5]) * cd14) *
               e.cos_lon +
           (p[90] * plg[1][2] + p[91] * plg[1][4] + p[92] * plg[1][6] + p[106] * plg[1][1] + p[107] * plg[1][3] +
            p[108] * plg[1][5] + (p[112] * plg[1][1] + p[113] * plg[1][3] + p[114] * plg[1][5]) * cd14) *
               e.sin_lon);
  t[11] = (1.0 + p[95] * plg[0][1]) * (1.0 + p[81] * dfa) * (1.0 + p[119] * plg[0][1] * cd14) *
          ((p[68] * plg[0][1] + p[69] * plg[0][3] + p[70] * plg[0][5]) * std::cos(sec_to_rad * (e.sec - p[71])));
  t[11] += (p[76] * plg[2][3] + p[77] * plg[2][5] + p[78] * plg[2][7]) *
           std::cos(sec_to_rad * (e.sec - p[79]) + 2.0 * deg_to_rad * e.lon) * (1.0 + p[137] * dfa);
  if (e.storm_form) {
    if (p[51] != 0.0) {
      t[12] =
          e.apt0 * (1.0 + p[132] * plg[0][1]) *
              ((p[52] * plg[1][2] + p[98] * plg[1][4] + p[67] * plg[1][6]) * std::cos(deg_to_rad * (e.lon - p[97]))) +
          e.apt0 * (p[133] * plg[1][1] + p[134] * plg[1][3] + p[135] * plg[1][5]) * cd14 *
              std::cos(deg_to_rad * (e.lon - p[136])) +
          e.apt0 * (p[55] * plg[0][1] + p[56] * plg[0][3] + p[57] * plg[0][5]) * std::cos(sec_to_rad * (e.sec - p[58]));
    }
  } else {
    t[12] =
        e.apdf * (1.0 + p[120] * plg[0][1]) *
            ((p[60] * plg[1][2] + p[61] * plg[1][4] + p[62] * plg[1][6]) * std::cos(deg_to_rad * (e.lon - p[63]))) +
        e.apdf * (p[115] * plg[1][1] + p[116] * plg[1][3] + p[117] * plg[1][5]) * cd14 *
            std::cos(deg_to_rad * (e.lon - p[118])) +
        e.apdf * (p[83] * plg[0][1] + p[84] * plg[0][3] + p[85] * plg[0][5]) * std::cos(sec_to_rad * (e.sec - p[75]));
  }
  double g = p[30];
  for (const double ti : t) g += ti;
  return g;
}

/// The lower-atmosphere variation of one parameter set (the model's GLOB7S).
double variation_lower(const Evaluation& e, const double* p) {
  const auto& plg = e.plg;
  double t[14]{};
  const auto [cd32, cd18, cd14, cd39] = seasonal_phases(e, p);
  t[0] = p[21] * e.dfa;
  t[1] = p[1] * plg[0][2] + p[2] * plg[0][4] + p[22] * plg[0][6] + p[26] * plg[0][1] + p[14] * plg[0][3] +
         p[59] * plg[0][5];
  t[2] = (p[18] + p[47] * plg[0][2] + p[29] * plg[0][4]) * cd32;
  t[3] = (p[15] + p[16] * plg[0][2] + p[30] * plg[0][4]) * cd18;
  t[4] = (p[9] * plg[0][1] + p[10] * plg[0][3] + p[20] * plg[0][5]) * cd14;
  t[5] = (p[37] * plg[0][1]) * cd39;
  {
    const double t71 = p[11] * plg[1][2] * cd14;
    const double t72 = p[12] * plg[1][2] * cd14;
    t[6] =
        ((p[3] * plg[1][1] + p[4] * plg[1][3] + t71) * e.ctloc + (p[6] * plg[1][1] + p[7] * plg[1][3] + t72) * e.stloc);
  }
  {
    const double t81 = (p[23] * plg[2][3] + p[35] * plg[2][5]) * cd14;
    const double t82 = (p[33] * plg[2][3] + p[36] * plg[2][5]) * cd14;
    t[7] = ((p[5] * plg[2][2] + p[41] * plg[2][4] + t81) * e.c2tloc +
            (p[8] * plg[2][2] + p[42] * plg[2][4] + t82) * e.s2tloc);
  }
  t[13] = p[39] * plg[3][3] * e.s3tloc + p[40] * plg[3][3] * e.c3tloc;
  t[8] = e.storm_form ? (p[50] * e.apt0 + p[96] * plg[0][2] * e.apt0) : e.apdf * (p[32] + p[45] * plg[0][2]);
  t[10] = (1.0 +
           plg[0][1] *
               (p[80] * std::cos(day_to_rad * (e.doy - p[81])) + p[85] * std::cos(2.0 * day_to_rad * (e.doy - p[86]))) +
           p[83] * std::cos(day_to_rad * (e.doy - p[84])) + p[87] * std::cos(2.0 * day_to_rad * (e.doy - p[88]))) *
          ((p[64] * plg[1][2] + p[65] * plg[1][4] + p[66] * plg[1][6] + p[74] * plg[1][1] + p[75] * plg[1][3] +
            p[76] * plg[1][5]) *
               e.cos_lon +
           (p[90] * plg[1][2] + p[91] * plg[1][4] + p[92] * plg[1][6] + p[77] * plg[1][1] + p[78] * plg[1][3] +
            p[79] * plg[1][5]) *
               e.sin_lon);
  double g = 0.0;
  for (const double ti : t) g += ti;
  return g;
}

// ---- profiles ----

/// Geopotential height difference between altitudes zz and zl [km].
double zeta(const Evaluation& e, double zz, double zl) {
  return (zz - zl) * (e.re + zl) / (e.re + zz);
}

/// Second derivatives of the natural-or-clamped cubic spline through (x, y), n <= 10.
void spline(const double* x, const double* y, int n, double yp1, double ypn, double* y2) {
  double u[10];
  if (yp1 > 0.99e30) {
    y2[0] = 0.0;
    u[0] = 0.0;
  } else {
    y2[0] = -0.5;
    u[0] = (3.0 / (x[1] - x[0])) * ((y[1] - y[0]) / (x[1] - x[0]) - yp1);
  }
  for (int i = 1; i < n - 1; ++i) {
    const double sig = (x[i] - x[i - 1]) / (x[i + 1] - x[i - 1]);
    const double p = sig * y2[i - 1] + 2.0;
    y2[i] = (sig - 1.0) / p;
    u[i] =
        (6.0 * ((y[i + 1] - y[i]) / (x[i + 1] - x[i]) - (y[i] - y[i - 1]) / (x[i] - x[i - 1])) / (x[i + 1] - x[i - 1]) -
         sig * u[i - 1]) /
        p;
  }
  double qn = 0.0, un = 0.0;
  if (!(ypn > 0.99e30)) {
    qn = 0.5;
    un = (3.0 / (x[n - 1] - x[n - 2])) * (ypn - (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]));
  }
  y2[n - 1] = (un - qn * u[n - 2]) / (qn * y2[n - 2] + 1.0);
  for (int k = n - 2; k >= 0; --k) y2[k] = y2[k] * y2[k + 1] + u[k];
}

double spline_value(const double* xa, const double* ya, const double* y2a, int n, double x) {
  int klo = 0, khi = n - 1;
  while (khi - klo > 1) {
    const int k = (khi + klo) / 2;
    if (xa[k] > x)
      khi = k;
    else
      klo = k;
  }
  const double h = xa[khi] - xa[klo];
  const double a = (xa[khi] - x) / h;
  const double b = (x - xa[klo]) / h;
  return a * ya[klo] + b * ya[khi] + ((a * a * a - a) * y2a[klo] + (b * b * b - b) * y2a[khi]) * h * h / 6.0;
}

/// The integral of the spline from xa[0] to x.
double spline_integral(const double* xa, const double* ya, const double* y2a, int n, double x) {
  double yi = 0.0;
  int klo = 0, khi = 1;
  while (x > xa[klo] && khi < n) {
    double xx = x;
    if (khi < n - 1) xx = x < xa[khi] ? x : xa[khi];
    const double h = xa[khi] - xa[klo];
    const double a = (xa[khi] - xx) / h;
    const double b = (xx - xa[klo]) / h;
    const double a2 = a * a, b2 = b * b;
    yi += ((1.0 - a2) * ya[klo] / 2.0 + b2 * ya[khi] / 2.0 +
           ((-(1.0 + a2 * a2) / 4.0 + a2 / 2.0) * y2a[klo] + (b2 * b2 / 4.0 - b2 / 2.0) * y2a[khi]) * h * h / 6.0) *
          h;
    ++klo;
    ++khi;
  }
  return yi;
}

/// Density (xm != 0) or temperature (xm == 0) through one spline layer of the middle or lower
/// atmosphere: the temperature at nodes zn (descending) with end gradients tgn.
struct LayerResult {
  double density;
  double temperature;
};
LayerResult through_layer(const Evaluation& e, double z, double d0, double xm, int mn, const double* zn,
                          const double* tn, const double* tgn) {
  double xs[10], ys[10], y2[10];
  const double z1 = zn[0], z2 = zn[mn - 1];
  const double t1 = tn[0], t2 = tn[mn - 1];
  const double zg = zeta(e, z, z1);
  const double zgdif = zeta(e, z2, z1);
  for (int k = 0; k < mn; ++k) {
    xs[k] = zeta(e, zn[k], z1) / zgdif;
    ys[k] = 1.0 / tn[k];
  }
  const double yd1 = -tgn[0] / (t1 * t1) * zgdif;
  const double yd2 = -tgn[1] / (t2 * t2) * zgdif * std::pow((e.re + z2) / (e.re + z1), 2.0);
  spline(xs, ys, mn, yd1, yd2, y2);
  const double x = zg / zgdif;
  const double tz = 1.0 / spline_value(xs, ys, y2, mn, x);
  double d = d0;
  if (xm != 0.0) {
    const double glb = e.gsurf / std::pow(1.0 + z1 / e.re, 2.0);
    const double gamm = xm * glb * zgdif / gas_constant;
    double expl = gamm * spline_integral(xs, ys, y2, mn, x);
    if (expl > 50.0) expl = 50.0;
    d = d * (t1 / tz) * std::exp(-expl);
  }
  return {d, tz};
}

constexpr int mn2 = 4, mn3 = 5;
constexpr double zn2[mn2] = {72.5, 55.0, 45.0, 32.5};
constexpr double zn3[mn3] = {32.5, 20.0, 15.0, 10.0, 0.0};

/// Middle and lower atmosphere (below 72.5 km): density of molecular weight xm (or, for
/// xm = 0, the temperature) at alt from d0 at 72.5 km (the model's DENSM).
double below_thermosphere(const Evaluation& e, double alt, double d0, double xm, double& tz) {
  if (alt > zn2[0]) return xm == 0.0 ? tz : d0;
  const double z = alt > zn2[mn2 - 1] ? alt : zn2[mn2 - 1];
  const LayerResult upper = through_layer(e, z, d0, xm, mn2, zn2, e.tn2, e.tgn2);
  tz = upper.temperature;
  if (alt > zn3[0]) return xm == 0.0 ? tz : upper.density;
  const LayerResult lower = through_layer(e, alt, upper.density, xm, mn3, zn3, e.tn3, e.tgn3);
  tz = lower.temperature;
  return xm == 0.0 ? tz : lower.density;
}

constexpr int mn1 = 5;

/// Thermosphere: the Bates-Walker profile above the lower boundary zlb, the spline of the
/// lower-thermosphere nodes below za (the model's DENSU). Returns the density of molecular
/// weight xm (the temperature when xm = 0); tz receives the temperature at alt.
double thermosphere_profile(Evaluation& e, double alt, double dlb, double tinf, double tlb, double xm, double alpha,
                            double& tz, double zlb, double s2, double* zn1) {
  const double za = zn1[0];
  const double z = alt > za ? alt : za;
  const double zg2 = zeta(e, z, zlb);
  const double tt = tinf - (tinf - tlb) * std::exp(-s2 * zg2);  // Bates temperature
  const double ta = tt;
  tz = tt;
  double result = tz;
  const Evaluation::LowerSpline* ls = nullptr;
  double x = 0.0;
  if (alt < za) {
    // the spline below za joins the Bates profile with its gradient there
    Evaluation::LowerSpline* slot = &e.lower_spline[0];
    if (slot->built && !(slot->tinf == tinf && slot->tlb == tlb)) slot = &e.lower_spline[1];
    if (!(slot->built && slot->tinf == tinf && slot->tlb == tlb)) {
      const double dta = (tinf - ta) * s2 * std::pow((e.re + zlb) / (e.re + za), 2.0);
      e.tgn1[0] = dta;
      e.tn1[0] = ta;
      slot->z1 = zn1[0];
      const double z2 = zn1[mn1 - 1];
      slot->t1 = e.tn1[0];
      const double t2 = e.tn1[mn1 - 1];
      slot->zgdif = zeta(e, z2, slot->z1);
      for (int k = 0; k < mn1; ++k) {
        slot->xs[k] = zeta(e, zn1[k], slot->z1) / slot->zgdif;
        slot->ys[k] = 1.0 / e.tn1[k];
      }
      const double yd1 = -e.tgn1[0] / (slot->t1 * slot->t1) * slot->zgdif;
      const double yd2 = -e.tgn1[1] / (t2 * t2) * slot->zgdif * std::pow((e.re + z2) / (e.re + slot->z1), 2.0);
      spline(slot->xs, slot->ys, mn1, yd1, yd2, slot->y2);
      slot->tinf = tinf;
      slot->tlb = tlb;
      slot->built = true;
    }
    ls = slot;
    const double zs = alt > zn1[mn1 - 1] ? alt : zn1[mn1 - 1];
    x = zeta(e, zs, ls->z1) / ls->zgdif;
    tz = 1.0 / spline_value(ls->xs, ls->ys, ls->y2, mn1, x);
    result = tz;
  }
  if (xm == 0.0) return result;

  // density above za
  double glb = e.gsurf / std::pow(1.0 + zlb / e.re, 2.0);
  const double gamma = xm * glb / (s2 * gas_constant * tinf);
  double expl = std::exp(-s2 * gamma * zg2);
  if (expl > 50.0) expl = 50.0;
  if (tt <= 0.0) expl = 50.0;
  const double densa = dlb * std::pow(tlb / tt, 1.0 + alpha + gamma) * expl;
  if (alt >= za) return densa;

  // density below za
  glb = e.gsurf / std::pow(1.0 + ls->z1 / e.re, 2.0);
  const double gamm = xm * glb * ls->zgdif / gas_constant;
  expl = gamm * spline_integral(ls->xs, ls->ys, ls->y2, mn1, x);
  if (expl > 50.0) expl = 50.0;
  if (tz <= 0.0) expl = 50.0;
  return densa * std::pow(ls->t1 / tz, 1.0 + alpha) * std::exp(-expl);
}

/// Chemistry / dissociation correction (the model's CCOR): r the target ratio, h1 the
/// transition scale length, zh the altitude of half r.
double chemistry(double alt, double r, double h1, double zh) {
  const double e = (alt - zh) / h1;
  if (e > 70.0) return 1.0;
  if (e < -70.0) return std::exp(r);
  return std::exp(r / (1.0 + std::exp(e)));
}
/// The two-scale form (CCOR2).
double chemistry2(double alt, double r, double h1, double zh, double h2) {
  const double e1 = (alt - zh) / h1;
  const double e2 = (alt - zh) / h2;
  if (e1 > 70.0 || e2 > 70.0) return 1.0;
  if (e1 < -70.0 && e2 < -70.0) return std::exp(r);
  return std::exp(r / (1.0 + 0.5 * (std::exp(e1) + std::exp(e2))));
}

/// Turbopause join of the diffusive density dd and the fully mixed density dm (DNET).
double turbopause(double dd, double dm, double zhm, double xmm, double xm) {
  double a = zhm / (xmm - xm);
  if (!(dm > 0.0 && dd > 0.0)) {
    if (dd == 0.0 && dm == 0.0) dd = 1.0;
    if (dm == 0.0) return dd;
    if (dd == 0.0) return dm;
  }
  const double ylog = a * std::log(dm / dd);
  if (ylog < -10.0) return dd;
  if (ylog > 10.0) return dm;
  a = dd * std::pow(1.0 + std::exp(ylog), 1.0 / a);
  return a;
}

double scale_height(const Evaluation& e, double alt, double xm, double temp) {
  const double g = e.gsurf / std::pow(1.0 + alt / e.re, 2.0);
  return gas_constant * temp / (g * xm);
}

struct Species {
  double he, o, n2, o2, ar, h, n, anomalous_o;
};

struct Thermosphere {
  Species d;
  double tinf;
  double t;
};

/// The thermosphere, alt >= 72.5 km (the model's GTS7).
Thermosphere thermosphere(Evaluation& e, double alt) {
  double zn1[mn1] = {120.0, 110.0, 100.0, 90.0, 72.5};
  constexpr double alpha[9] = {-0.38, 0.0, 0.0, 0.0, 0.17, 0.0, -0.38, 0.0, 0.0};
  constexpr double altl[8] = {200.0, 300.0, 160.0, 250.0, 240.0, 450.0, 320.0, 450.0};
  const double za = c::pdl[1][15];
  zn1[0] = za;
  Thermosphere out{};
  const double z = alt;

  // exospheric temperature, lower-boundary gradient and temperature
  const double tinf = alt > zn1[0] ? c::ptm[0] * c::pt[0] * (1.0 + variation_upper(e, c::pt)) : c::ptm[0] * c::pt[0];
  const double g0v = alt > zn1[4] ? c::ptm[3] * c::ps[0] * (1.0 + variation_upper(e, c::ps)) : c::ptm[3] * c::ps[0];
  const double tlb = c::ptm[1] * (1.0 + variation_upper(e, c::pd[3])) * c::pd[3][0];
  const double s = g0v / (tinf - tlb);

  // lower-thermosphere temperature nodes (their variations matter only below 300 km)
  if (alt < 300.0) {
    e.tn1[1] = c::ptm[6] * c::ptl[0][0] / (1.0 - variation_lower(e, c::ptl[0]));
    e.tn1[2] = c::ptm[2] * c::ptl[1][0] / (1.0 - variation_lower(e, c::ptl[1]));
    e.tn1[3] = c::ptm[7] * c::ptl[2][0] / (1.0 - variation_lower(e, c::ptl[2]));
    e.tn1[4] = c::ptm[4] * c::ptl[3][0] / (1.0 - variation_lower(e, c::ptl[3]));
    e.tgn1[1] = c::ptm[8] * c::pma[8][0] * (1.0 + variation_lower(e, c::pma[8])) * e.tn1[4] * e.tn1[4] /
                std::pow(c::ptm[4] * c::ptl[3][0], 2.0);
  } else {
    e.tn1[1] = c::ptm[6] * c::ptl[0][0];
    e.tn1[2] = c::ptm[2] * c::ptl[1][0];
    e.tn1[3] = c::ptm[7] * c::ptl[2][0];
    e.tn1[4] = c::ptm[4] * c::ptl[3][0];
    e.tgn1[1] = c::ptm[8] * c::pma[8][0] * e.tn1[4] * e.tn1[4] / std::pow(c::ptm[4] * c::ptl[3][0], 2.0);
  }

  const double g28 = variation_upper(e, c::pd[2]);
  const double zhf =
      c::pdl[1][24] * (1.0 + c::pdl[0][24] * std::sin(deg_to_rad * e.lat) * std::cos(day_to_rad * (e.doy - c::pt[13])));
  const double xmm = c::pdm[2][4];
  const double zlb = c::ptm[5];
  double& tz_out = out.t;
  double tz = 0.0;
  auto profile = [&](double at, double dlb, double xm, double alph, double& temp) {
    return thermosphere_profile(e, at, dlb, tinf, tlb, xm, alph, temp, zlb, s, zn1);
  };

  // N2
  const double db28 = c::pdm[2][0] * std::exp(g28) * c::pd[2][0];
  out.d.n2 = profile(z, db28, 28.0, alpha[2], tz_out);
  const double zh28 = c::pdm[2][2] * zhf;
  const double zhm28 = c::pdm[2][3] * c::pdl[1][5];
  const double b28 = profile(zh28, db28, 28.0 - xmm, alpha[2] - 1.0, tz);
  if (z <= altl[2]) {
    e.dm28 = profile(z, b28, xmm, alpha[2], tz);
    out.d.n2 = turbopause(out.d.n2, e.dm28, zhm28, xmm, 28.0);
  }

  // The other species: the diffusive profile from the lower boundary and, below its cutoff
  // altitude, the join to the fully mixed profile at the turbopause (b: the mixed density at
  // the species' turbopause height, which the mixing-ratio corrections use).
  struct Species {
    double density;
    double b;
  };
  auto species = [&](const double* pd_row, int m, double xm, double alph, bool mixed) {
    const double db = c::pdm[m][0] * std::exp(variation_upper(e, pd_row)) * pd_row[0];
    Species sp{profile(z, db, xm, alph, tz_out), 0.0};
    if (mixed) {
      sp.b = profile(c::pdm[m][2], db, xm - xmm, alph - 1.0, tz_out);
      const double dm = profile(z, sp.b, xmm, 0.0, tz_out);
      sp.density = turbopause(sp.density, dm, zhm28, xmm, xm);
    }
    return sp;
  };

  // He
  const Species he = species(c::pd[0], 0, 4.0, alpha[0], z < altl[0]);
  out.d.he = he.density;
  if (z < altl[0]) {
    const double rl = std::log(b28 * c::pdm[0][1] / he.b);
    out.d.he *= chemistry(z, rl, c::pdm[0][5] * c::pdl[1][1], c::pdm[0][4] * c::pdl[1][0]);
  }

  // O
  out.d.o = species(c::pd[1], 1, 16.0, alpha[1], z <= altl[1]).density;
  if (z <= altl[1]) {
    const double rl = c::pdm[1][1] * c::pdl[1][16] * (1.0 + c::pdl[0][23] * (e.f107a - 150.0));
    out.d.o *= chemistry2(z, rl, c::pdm[1][5] * c::pdl[1][3], c::pdm[1][4] * c::pdl[1][2], c::pdm[1][5] * c::pdl[1][4]);
    out.d.o *= chemistry(z, c::pdm[1][3] * c::pdl[1][14], c::pdm[1][7] * c::pdl[1][13], c::pdm[1][6] * c::pdl[1][12]);
  }

  // O2
  const Species o2 = species(c::pd[4], 3, 32.0, alpha[3], z <= altl[3]);
  out.d.o2 = o2.density;
  if (z <= altl[3]) {
    const double rl = std::log(b28 * c::pdm[3][1] / o2.b);
    out.d.o2 *= chemistry(z, rl, c::pdm[3][5] * c::pdl[1][7], c::pdm[3][4] * c::pdl[1][6]);
  }
  {
    // general departure from diffusive equilibrium above the lower boundary
    const double rc32 = c::pdm[3][3] * c::pdl[1][23] * (1.0 + c::pdl[0][23] * (e.f107a - 150.0));
    out.d.o2 *=
        chemistry2(z, rc32, c::pdm[3][7] * c::pdl[1][22], c::pdm[3][6] * c::pdl[1][21], c::pdm[3][7] * c::pdl[0][22]);
  }

  // Ar
  const Species ar = species(c::pd[5], 4, 40.0, alpha[4], z <= altl[4]);
  out.d.ar = ar.density;
  if (z <= altl[4]) {
    const double rl = std::log(b28 * c::pdm[4][1] / ar.b);
    out.d.ar *= chemistry(z, rl, c::pdm[4][5] * c::pdl[1][9], c::pdm[4][4] * c::pdl[1][8]);
  }

  // H
  const Species h = species(c::pd[6], 5, 1.0, alpha[6], z <= altl[6]);
  out.d.h = h.density;
  if (z <= altl[6]) {
    const double rl = std::log(b28 * c::pdm[5][1] * std::sqrt(c::pdl[1][17] * c::pdl[1][17]) / h.b);
    out.d.h *= chemistry(z, rl, c::pdm[5][5] * c::pdl[1][11], c::pdm[5][4] * c::pdl[1][10]);
    out.d.h *= chemistry(z, c::pdm[5][3] * c::pdl[1][20], c::pdm[5][7] * c::pdl[1][19], c::pdm[5][6] * c::pdl[1][18]);
  }

  // N
  const Species n = species(c::pd[7], 6, 14.0, alpha[7], z <= altl[7]);
  out.d.n = n.density;
  if (z <= altl[7]) {
    const double rl = std::log(b28 * c::pdm[6][1] * std::sqrt(c::pdl[0][2] * c::pdl[0][2]) / n.b);
    out.d.n *= chemistry(z, rl, c::pdm[6][5] * c::pdl[0][1], c::pdm[6][4] * c::pdl[0][0]);
    out.d.n *= chemistry(z, c::pdm[6][3] * c::pdl[0][5], c::pdm[6][7] * c::pdl[0][4], c::pdm[6][6] * c::pdl[0][3]);
  }

  // anomalous (hot) oxygen
  const double g16h = variation_upper(e, c::pd[8]);
  const double db16h = c::pdm[7][0] * std::exp(g16h) * c::pd[8][0];
  const double tho = c::pdm[7][9] * c::pdl[0][6];
  const double dd = thermosphere_profile(e, z, db16h, tho, tho, 16.0, alpha[8], tz_out, zlb, s, zn1);
  const double zsht = c::pdm[7][5];
  const double zmho = c::pdm[7][4];
  const double zsho = scale_height(e, zmho, 16.0, tho);
  out.d.anomalous_o = dd * std::exp(-zsht / zsho * (std::exp(-(z - zmho) / zsht) - 1.0));

  // temperature at the altitude
  (void)thermosphere_profile(e, std::sqrt(alt * alt), 1.0, tinf, tlb, 0.0, 0.0, tz_out, zlb, s, zn1);
  out.tinf = tinf;
  return out;
}

double mass_of(const Species& d, bool with_anomalous_o) {
  const double m = 4.0 * d.he + 16.0 * d.o + 28.0 * d.n2 + 32.0 * d.o2 + 40.0 * d.ar + d.h + 14.0 * d.n;
  return amu_grams * (with_anomalous_o ? m + 16.0 * d.anomalous_o : m);
}

}  // namespace

Nrlmsise00Output nrlmsise00(const Nrlmsise00Input& in) {
  constexpr double rad_to_deg = 180.0 / 3.14159265358979323846;
  Evaluation e{};
  e.doy = in.day_of_year;
  e.sec = in.ut_seconds;
  e.alt = in.altitude / 1e3;
  e.lat = in.latitude * rad_to_deg;
  e.lon = in.longitude * rad_to_deg;
  e.lst = in.local_solar_time;
  e.f107a = in.f107a;
  e.f107 = in.f107;
  e.ap = in.ap;
  e.storm_form = in.ap_history.has_value();
  if (in.ap_history) e.aph = *in.ap_history;
  gravity_and_radius(e);
  harmonics(e);

  constexpr double zmix = 62.5;
  const double alt_thermo = e.alt > zn2[0] ? e.alt : zn2[0];
  const Thermosphere th = thermosphere(e, alt_thermo);
  Species d = th.d;
  double temperature = th.t;
  if (e.alt < zn2[0]) {
    // Middle atmosphere: temperature nodes as linear functions of the lower-atmosphere
    // expansion, then full mixing below 62.5 km with a linear transition up to 72.5 km.
    e.tgn2[0] = e.tgn1[1];
    e.tn2[0] = e.tn1[4];
    e.tn2[1] = c::pma[0][0] * c::pavgm[0] / (1.0 - variation_lower(e, c::pma[0]));
    e.tn2[2] = c::pma[1][0] * c::pavgm[1] / (1.0 - variation_lower(e, c::pma[1]));
    e.tn2[3] = c::pma[2][0] * c::pavgm[2] / (1.0 - variation_lower(e, c::pma[2]));
    e.tgn2[1] = c::pavgm[8] * c::pma[9][0] * (1.0 + variation_lower(e, c::pma[9])) * e.tn2[3] * e.tn2[3] /
                std::pow(c::pma[2][0] * c::pavgm[2], 2.0);
    e.tn3[0] = e.tn2[3];
    if (e.alt < zn3[0]) {
      e.tgn3[0] = e.tgn2[1];
      e.tn3[1] = c::pma[3][0] * c::pavgm[3] / (1.0 - variation_lower(e, c::pma[3]));
      e.tn3[2] = c::pma[4][0] * c::pavgm[4] / (1.0 - variation_lower(e, c::pma[4]));
      e.tn3[3] = c::pma[5][0] * c::pavgm[5] / (1.0 - variation_lower(e, c::pma[5]));
      e.tn3[4] = c::pma[6][0] * c::pavgm[6] / (1.0 - variation_lower(e, c::pma[6]));
      e.tgn3[1] = c::pma[7][0] * c::pavgm[7] * (1.0 + variation_lower(e, c::pma[7])) * e.tn3[4] * e.tn3[4] /
                  std::pow(c::pma[6][0] * c::pavgm[6], 2.0);
    }
    const double dmc = e.alt > zmix ? 1.0 - (zn2[0] - e.alt) / (zn2[0] - zmix) : 0.0;
    const double dz28 = th.d.n2;
    double tz = 0.0;
    double dmr = th.d.n2 / e.dm28 - 1.0;
    d.n2 = below_thermosphere(e, e.alt, e.dm28, c::pdm[2][4], tz) * (1.0 + dmr * dmc);
    dmr = th.d.he / (dz28 * c::pdm[0][1]) - 1.0;
    d.he = d.n2 * c::pdm[0][1] * (1.0 + dmr * dmc);
    d.o = 0.0;
    d.anomalous_o = 0.0;
    dmr = th.d.o2 / (dz28 * c::pdm[3][1]) - 1.0;
    d.o2 = d.n2 * c::pdm[3][1] * (1.0 + dmr * dmc);
    dmr = th.d.ar / (dz28 * c::pdm[4][1]) - 1.0;
    d.ar = d.n2 * c::pdm[4][1] * (1.0 + dmr * dmc);
    d.h = 0.0;
    d.n = 0.0;
    // the temperature profile does not depend on the molecular weight: the N2 pass gave it
    temperature = tz;
  }

  // SI: cm^-3 -> m^-3, g/cm^3 -> kg/m^3
  Nrlmsise00Output out{};
  out.he = d.he * 1e6;
  out.o = d.o * 1e6;
  out.n2 = d.n2 * 1e6;
  out.o2 = d.o2 * 1e6;
  out.ar = d.ar * 1e6;
  out.h = d.h * 1e6;
  out.n = d.n * 1e6;
  out.anomalous_o = d.anomalous_o * 1e6;
  out.mass_density = mass_of(d, false) * 1e3;
  out.drag_density = mass_of(d, true) * 1e3;
  out.exospheric_temperature = th.tinf;
  out.temperature = temperature;
  return out;
}

}  // namespace sailcone::atmosphere
