#include "sailcone/periodic/invariant_torus.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/internal/parallel_for.hpp"
#include "sailcone/sim/metrics.hpp"

namespace sailcone::periodic {

namespace {

using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

constexpr double torus_two_pi = 2.0 * constants::pi;

double wrap_angle(double a) {
  return std::remainder(a, torus_two_pi);
}  // to [-pi, pi]

void check_torus_option(const char* name, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi) || !std::isfinite(v)) {
    throw input_error(fmt::format("'{}' must be in [{}, {}], got {}", name, lo, hi, v));
  }
}

/// The graph's coordinates: a reference attitude R_c and the plane normal to n_c = R_c z.
struct TorusChart {
  Eigen::Matrix3d r_c;
  Eigen::Vector3d n_c, e1, e2;
  double w_o;  ///< [rad/s] the scale of the rates
};

/// The chart whose reference attitude is q_AC (normalized here).
TorusChart torus_chart_of(Eigen::Quaterniond q, double w_o) {
  q.normalize();
  TorusChart c{};
  c.r_c = q.toRotationMatrix();
  c.e1 = c.r_c.col(0);
  c.e2 = c.r_c.col(1);
  c.n_c = c.r_c.col(2);
  c.w_o = w_o;
  return c;
}

/// The chart centred on a state's attitude.
TorusChart torus_chart_at(const sim::State& x, double w_o) {
  return torus_chart_of(Eigen::Quaterniond(x[0], x[1], x[2], x[3]), w_o);
}

Eigen::Matrix3d off_reference_rotation(const Eigen::Vector3d& rv) {
  const double a = rv.norm();
  return a > 0.0 ? Eigen::AngleAxisd(a, rv / a).toRotationMatrix() : Eigen::Matrix3d::Identity();
}

sim::State torus_encode(const TorusChart& c, const Vec5& y, double theta) {
  const Eigen::Matrix3d r =
      off_reference_rotation(y(0) * c.e1 + y(1) * c.e2) * c.r_c * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ());
  const Eigen::Quaterniond q(r);
  const Eigen::Vector3d w_C = r.transpose() * (c.w_o * y.tail<3>());
  return {q.w(), q.x(), q.y(), q.z(), w_C.x(), w_C.y(), w_C.z()};
}

struct CirclePoint {
  Vec5 y;
  double theta;
};

CirclePoint torus_decode(const TorusChart& c, const sim::State& x) {
  Eigen::Quaterniond q(x[0], x[1], x[2], x[3]);
  q.normalize();
  const Eigen::Matrix3d r = q.toRotationMatrix();
  const Eigen::Vector3d n = r.col(2);
  // The rotation about an axis normal to n_c that takes n_c to n: its axis is n_c x n.
  const Eigen::Vector3d ax = c.n_c.cross(n);
  const double s = ax.norm();
  const double ang = std::atan2(s, c.n_c.dot(n));
  const Eigen::Vector3d rv = s > 0.0 ? Eigen::Vector3d(ax * (ang / s)) : Eigen::Vector3d::Zero();
  const Eigen::Matrix3d m = c.r_c.transpose() * off_reference_rotation(rv).transpose() * r;  // R_z(theta)
  CirclePoint p{};
  p.theta = std::atan2(m(1, 0), m(0, 0));
  const Eigen::Vector3d w_A = r * Eigen::Vector3d(x[4], x[5], x[6]);
  p.y << rv.dot(c.e1), rv.dot(c.e2), w_A / c.w_o;
  return p;
}

/// The once-per-orbit map and its cost, on the torus's own integration tolerances.
class StroboscopicMap {
 public:
  StroboscopicMap(const sim::Plant& plant, const TorusChart& chart, const InvariantTorusOptions& o)
      : plant_(plant), chart_(chart) {
    io_.duration_orbits = 1.0;
    io_.samples_per_orbit = 1.0;
    io_.relative_tolerance = o.relative_tolerance;
    io_.absolute_tolerance = o.absolute_tolerance;
  }
  [[nodiscard]] CirclePoint operator()(const Vec5& y, double theta) const {
    const sim::Trajectory t = sim::simulate(plant_, torus_encode(chart_, y, theta), io_);
    rhs_ += t.rhs_calls;
    return torus_decode(chart_, t.samples.back().state);
  }
  /// One orbit from (y, theta) sampled `samples` times, for the statistics.
  [[nodiscard]] sim::Trajectory orbit(const Vec5& y, double theta, double samples) const {
    sim::IntegrationOptions io = io_;
    io.samples_per_orbit = samples;
    sim::Trajectory t = sim::simulate(plant_, torus_encode(chart_, y, theta), io);
    rhs_ += t.rhs_calls;
    return t;
  }
  [[nodiscard]] long rhs() const { return rhs_; }

 private:
  const sim::Plant& plant_;
  TorusChart chart_;
  sim::IntegrationOptions io_;
  mutable std::atomic<long> rhs_{0};
};

/// A trigonometric polynomial through M nodes, for several components at once. Safe to call
/// from several threads (the statistics' orbits evaluate it in parallel).
class TrigInterpolant {
 public:
  TrigInterpolant(int m, const Eigen::MatrixXd& values) : m_(m), values_(values) {}  // values: components x M
  [[nodiscard]] Eigen::VectorXd at(double theta) const {
    Eigen::VectorXd w, dw;
    trig_weights(m_, theta, w, dw);
    return values_ * w;
  }
  [[nodiscard]] Eigen::VectorXd slope(double theta) const {
    Eigen::VectorXd w, dw;
    trig_weights(m_, theta, w, dw);
    return values_ * dw;
  }
  /// With the weights (or their derivatives) at some theta already taken.
  [[nodiscard]] Eigen::VectorXd with(const Eigen::VectorXd& weights) const { return values_ * weights; }

 private:
  int m_;
  Eigen::MatrixXd values_;
};

std::vector<double> torus_nodes(int m) {
  std::vector<double> t(static_cast<std::size_t>(m));
  for (int j = 0; j < m; ++j) t[static_cast<std::size_t>(j)] = torus_two_pi * j / m;
  return t;
}

Eigen::MatrixXd node_matrix(const std::vector<Vec5>& y) {
  Eigen::MatrixXd v(5, static_cast<Eigen::Index>(y.size()));
  for (std::size_t j = 0; j < y.size(); ++j) v.col(static_cast<Eigen::Index>(j)) = y[j];
  return v;
}

/// The first guess: a least-squares trigonometric fit of the iterates of the map, on M nodes.
std::vector<Vec5> fitted_circle(const std::vector<CirclePoint>& pts, int m) {
  const int n_harm = std::min((m - 1) / 2, static_cast<int>(pts.size() / 3));
  const int cols = 2 * n_harm + 1;
  Eigen::MatrixXd a(static_cast<Eigen::Index>(pts.size()), cols);
  Eigen::MatrixXd b(static_cast<Eigen::Index>(pts.size()), 5);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    a(r, 0) = 1.0;
    for (int k = 1; k <= n_harm; ++k) {
      a(r, 2 * k - 1) = std::cos(k * pts[i].theta);
      a(r, 2 * k) = std::sin(k * pts[i].theta);
    }
    b.row(r) = pts[i].y.transpose();
  }
  // A small ridge keeps the fit bounded where the iterates leave gaps (a rotation number near
  // a rational with a small denominator).
  Eigen::MatrixXd n = a.transpose() * a;
  n.diagonal().array() += 1e-10 * static_cast<double>(pts.size());
  const Eigen::MatrixXd c = n.ldlt().solve(a.transpose() * b);
  std::vector<Vec5> y(static_cast<std::size_t>(m));
  for (int j = 0; j < m; ++j) {
    const double t = torus_two_pi * j / m;
    Eigen::RowVectorXd e(cols);
    e(0) = 1.0;
    for (int k = 1; k <= n_harm; ++k) {
      e(2 * k - 1) = std::cos(k * t);
      e(2 * k) = std::sin(k * t);
    }
    y[static_cast<std::size_t>(j)] = (e * c).transpose();
  }
  return y;
}

/// The map at every node, with (when `jacobian`) the central differences in y and, when
/// `with_theta`, in theta.
struct NodeImages {
  std::vector<CirclePoint> image;
  std::vector<Mat5> dy_dy;  ///< d y' / d y
  std::vector<Vec5> dt_dy;  ///< d theta' / d y
  std::vector<Vec5> dy_dt;  ///< d y' / d theta
  std::vector<double> dt_dt;
};

NodeImages map_torus_nodes(const StroboscopicMap& map, const std::vector<Vec5>& y, const std::vector<double>& theta,
                           bool jacobian, bool with_theta, double h) {
  const std::size_t m = y.size();
  NodeImages r;
  r.image.resize(m);
  if (jacobian) {
    r.dy_dy.resize(m);
    r.dt_dy.resize(m);
  }
  if (with_theta) {
    r.dy_dt.resize(m);
    r.dt_dt.resize(m);
  }
  const int per = 1 + (jacobian ? 10 : 0) + (with_theta ? 2 : 0);
  std::vector<CirclePoint> all(m * static_cast<std::size_t>(per));
  internal::parallel_for_nested(all.size(), [&](std::size_t i) {
    const std::size_t j = i / static_cast<std::size_t>(per);
    const int k = static_cast<int>(i % static_cast<std::size_t>(per));
    Vec5 yy = y[j];
    double tt = theta[j];
    if (k >= 1 && k <= 10 && jacobian) {
      yy((k - 1) / 2) += (k % 2 == 1 ? h : -h);
    } else if (k >= 1) {
      const int kt = jacobian ? k - 10 : k;
      tt += (kt == 1 ? h : -h);
    }
    all[i] = map(yy, tt);
  });
  for (std::size_t j = 0; j < m; ++j) {
    const CirclePoint* p = &all[j * static_cast<std::size_t>(per)];
    r.image[j] = p[0];
    int k = 1;
    if (jacobian) {
      for (int c = 0; c < 5; ++c, k += 2) {
        r.dy_dy[j].col(c) = (p[k].y - p[k + 1].y) / (2.0 * h);
        r.dt_dy[j](c) = wrap_angle(p[k].theta - p[k + 1].theta) / (2.0 * h);
      }
    }
    if (with_theta) {
      r.dy_dt[j] = (p[k].y - p[k + 1].y) / (2.0 * h);
      r.dt_dt[j] = wrap_angle(p[k].theta - p[k + 1].theta) / (2.0 * h);
    }
  }
  return r;
}

double largest_collocation_residual(const std::vector<CirclePoint>& image, const TrigInterpolant& k,
                                    Eigen::VectorXd* out = nullptr) {
  double worst = 0.0;
  if (out != nullptr) out->resize(static_cast<Eigen::Index>(5 * image.size()));
  for (std::size_t j = 0; j < image.size(); ++j) {
    const Vec5 r = image[j].y - Vec5(k.at(image[j].theta));
    worst = std::max(worst, r.cwiseAbs().maxCoeff());
    if (out != nullptr) out->segment<5>(static_cast<Eigen::Index>(5 * j)) = r;
  }
  return worst;
}

/// Unwrapped spin_advances theta' - theta at the nodes, continuous from node to node.
std::vector<double> spin_advances(const std::vector<CirclePoint>& image, const std::vector<double>& theta) {
  std::vector<double> d(theta.size());
  for (std::size_t j = 0; j < theta.size(); ++j) {
    d[j] = wrap_angle(image[j].theta - theta[j]);
    if (j > 0) d[j] = d[j - 1] + wrap_angle(d[j] - d[j - 1]);
  }
  return d;
}

}  // namespace

void trig_weights(int m, double theta, Eigen::VectorXd& w, Eigen::VectorXd& dw) {
  // w_j = (1 + 2 sum_k cos k d_j) / M with d_j = theta - 2 pi j / M; the cos and sin of k d_j by
  // rotation, e^{i k d} = e^{i (k-1) d} e^{i d}: one sincos a node instead of (M - 1) / 2 (the
  // sincos were half of a torus's time). The recurrence loses about k eps, under 1e-13 for
  // any node count the options allow.
  const int nh = (m - 1) / 2;
  w.resize(m);
  dw.resize(m);
  for (int j = 0; j < m; ++j) {
    const std::complex<double> e = std::polar(1.0, theta - torus_two_pi * j / m);
    double s = 0.5;
    double ds = 0.0;
    std::complex<double> ek = e;
    for (int k = 1; k <= nh; ++k) {
      s += ek.real();
      ds -= k * ek.imag();
      ek *= e;
    }
    w(j) = 2.0 * s / m;
    dw(j) = 2.0 * ds / m;
  }
}

sim::State torus_state(const InvariantTorus& torus, double theta) {
  if (torus.y.empty()) throw input_error("torus_state: the torus has no nodes (it did not converge)");
  const TorusChart c = torus_chart_of(torus.reference_AC, torus.orbit_rate);
  const TrigInterpolant k(static_cast<int>(torus.y.size()), node_matrix(torus.y));
  return torus_encode(c, Vec5(k.at(theta)), theta);
}

double torus_angle(const InvariantTorus& torus, const sim::State& x) {
  return torus_decode(torus_chart_of(torus.reference_AC, torus.orbit_rate), x).theta;
}

void InvariantTorusOptions::validate() const {
  check_torus_option("nodes", nodes, 5, 401);
  check_torus_option("max_nodes", max_nodes, nodes, 401);
  if (nodes % 2 == 0) throw input_error(fmt::format("'nodes' must be odd, got {}", nodes));
  check_torus_option("tolerance", tolerance, 1e-14, 1e-2);
  check_torus_option("off_node_tolerance", off_node_tolerance, tolerance, 1.0);
  check_torus_option("max_newton", max_newton, 1, 100);
  check_torus_option("difference_step", difference_step, 1e-9, 1e-2);
  check_torus_option("relative_tolerance", relative_tolerance, 1e-14, 1e-6);
  check_torus_option("absolute_tolerance", absolute_tolerance, 1e-16, 1e-6);
  check_torus_option("guess_orbits", guess_orbits, 10, 100000);
  check_torus_option("lyapunov_iterates", lyapunov_iterates, 10, 10000000);
  check_torus_option("samples_per_orbit", samples_per_orbit, 4.0, 1e6);
}

const char* to_string(TorusTermination t) {
  switch (t) {
    case TorusTermination::converged:
      return "converged";
    case TorusTermination::newton_failed:
      return "newton_failed";
    case TorusTermination::not_resolved:
      return "not_resolved";
  }
  return "?";
}

namespace {

/// d(residuals)/d(node values) of the collocation equations y'(K(theta_j), theta_j) - K(theta_j')
/// = 0, from the maps' differences at the nodes.
Eigen::MatrixXd collocation_jacobian(const NodeImages& maps, const std::vector<Vec5>& y) {
  const int m = static_cast<int>(y.size());
  const auto n5 = static_cast<Eigen::Index>(5 * m);
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(n5, n5);
  Eigen::VectorXd w, dw;
  for (int j = 0; j < m; ++j) {
    const CirclePoint& p = maps.image[static_cast<std::size_t>(j)];
    trig_weights(m, p.theta, w, dw);
    const Vec5 slope = node_matrix(y) * dw;
    const auto rj = static_cast<Eigen::Index>(5 * j);
    for (int i = 0; i < m; ++i) {
      jac.block<5, 5>(rj, 5 * i).diagonal().array() -= w(i);
    }
    jac.block<5, 5>(rj, rj) +=
        maps.dy_dy[static_cast<std::size_t>(j)] - slope * maps.dt_dy[static_cast<std::size_t>(j)].transpose();
  }
  return jac;
}

/// The mean cone angle beta over one orbit's samples, the first (the orbit before's last) left out.
double orbit_mean_cone(const sim::Trajectory& tr) {
  double sum = 0.0;
  for (std::size_t i = 1; i < tr.samples.size(); ++i) sum += tr.samples[i].beta;
  return sum / static_cast<double>(tr.samples.size() - 1);
}

/// The Birkhoff average over the circle map's iterates `orbit_theta` of a quantity known at
/// equally spaced points of the circle (interpolated between them).
double birkhoff_mean(const std::vector<double>& at_points, const std::vector<double>& orbit_theta) {
  const auto s = static_cast<Eigen::Index>(at_points.size());
  Eigen::MatrixXd values(1, s);
  for (Eigen::Index i = 0; i < s; ++i) values(0, i) = at_points[static_cast<std::size_t>(i)];
  const TrigInterpolant on(static_cast<int>(s), values);
  double sum = 0.0;
  for (double ti : orbit_theta) sum += on.at(ti)(0);
  return sum / static_cast<double>(orbit_theta.size());
}

/// The circle map's iterates from theta = 0, with the increment interpolated from the nodes'
/// (the same weights, so the same bits, as the stability's QR iteration).
std::vector<double> circle_iterates(const std::vector<double>& advance, int iters) {
  const int m = static_cast<int>(advance.size());
  Eigen::MatrixXd adv_values(1, m);
  for (int j = 0; j < m; ++j) adv_values(0, j) = advance[static_cast<std::size_t>(j)];
  const TrigInterpolant adv_of(m, adv_values);
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(iters));
  Eigen::VectorXd wt, dwt;
  double t = 0.0;
  for (int i = 0; i < iters; ++i) {
    out.push_back(t);
    trig_weights(m, t, wt, dwt);
    t = wrap_angle(t + adv_of.with(wt)(0));
  }
  return out;
}

/// A solved circle's nodes, stability (the normal exponents), rotation number and statistics,
/// into r.
void finish_torus(const sim::Plant& plant, const TorusChart& chart, const StroboscopicMap& map,
                  const std::vector<Vec5>& y, const std::vector<double>& theta, const Eigen::Vector3d& reference_L,
                  const InvariantTorusOptions& o, InvariantTorus& r) {
  const double w_o = chart.w_o;
  const int m = static_cast<int>(y.size());
  const double h = o.difference_step;
  r.theta = theta;
  r.y = y;
  // At t = 0, L is A turned by the orbit's argument of latitude there.
  const Eigen::Matrix3d r_LA = sim::AttitudeDynamics(plant).lvlh_from_inertial(0.0);
  for (std::size_t j = 0; j < y.size(); ++j) {
    const sim::State x = torus_encode(chart, y[j], theta[j]);
    const Eigen::Quaterniond q(x[0], x[1], x[2], x[3]);
    r.n_L.push_back(r_LA * q.normalized().toRotationMatrix().col(2));
  }

  // The linearized map along the circle, with the theta columns, at the nodes.
  const NodeImages full = map_torus_nodes(map, y, theta, true, true, h);
  std::vector<double> adv = spin_advances(full.image, theta);
  Eigen::MatrixXd jac_values(36, m);
  for (int j = 0; j < m; ++j) {
    const auto u = static_cast<std::size_t>(j);
    Mat6 jj;
    jj.topLeftCorner<5, 5>() = full.dy_dy[u];
    jj.topRightCorner<5, 1>() = full.dy_dt[u];
    jj.bottomLeftCorner<1, 5>() = full.dt_dy[u].transpose();
    jj(5, 5) = full.dt_dt[u];
    jac_values.col(j) = Eigen::Map<const Eigen::Matrix<double, 36, 1>>(jj.data());
  }
  Eigen::MatrixXd adv_values(1, m);
  for (int j = 0; j < m; ++j) adv_values(0, j) = adv[static_cast<std::size_t>(j)];
  const TrigInterpolant jac_of(m, jac_values);
  const TrigInterpolant adv_of(m, adv_values);
  const TrigInterpolant k(m, node_matrix(y));
  // The weights at one theta serve the Jacobian, the advance and the tangent there.
  Eigen::VectorXd wt, dwt;
  const auto tangent = [&](const Eigen::VectorXd& dweights) {
    Vec6 v;
    v.head<5>() = k.with(dweights);
    v(5) = 1.0;
    return Vec6(v.normalized());
  };

  // QR along the circle map's iterates, the tangent held as the first direction.
  double t = 0.0;
  double lift = 0.0;
  trig_weights(m, t, wt, dwt);
  Vec6 v = tangent(dwt);
  Eigen::Matrix<double, 6, 5> u = Eigen::Matrix<double, 6, 5>::Identity();
  u -= v * (v.transpose() * u);
  u = Eigen::HouseholderQR<Eigen::Matrix<double, 6, 5>>(u).householderQ() * Eigen::Matrix<double, 6, 5>::Identity();
  Eigen::Matrix<double, 5, 1> sums = Eigen::Matrix<double, 5, 1>::Zero();
  double tangent_sum = 0.0;
  const int iters = o.lyapunov_iterates;
  std::vector<double> orbit_theta;
  orbit_theta.reserve(static_cast<std::size_t>(iters));
  for (int i = 0; i < iters; ++i) {
    orbit_theta.push_back(t);
    const Eigen::VectorXd jv = jac_of.with(wt);
    const Mat6 jt = Eigen::Map<const Mat6>(jv.data());
    const double d = adv_of.with(wt)(0);
    lift += d;
    const double t2 = wrap_angle(t + d);
    trig_weights(m, t2, wt, dwt);  // for the tangent at t2, and the next step's Jacobian and advance
    const Vec6 v2 = tangent(dwt);
    tangent_sum += std::log(std::abs(v2.dot(jt * v)));
    Eigen::Matrix<double, 6, 5> z = jt * u;
    z -= v2 * (v2.transpose() * z);
    Eigen::HouseholderQR<Eigen::Matrix<double, 6, 5>> qr(z);
    const Eigen::Matrix<double, 6, 5> q = qr.householderQ() * Eigen::Matrix<double, 6, 5>::Identity();
    const Eigen::Matrix<double, 6, 5> rr = qr.matrixQR();
    for (int c = 0; c < 5; ++c) sums(c) += std::log(std::abs(rr(c, c)));
    // q spans z's columns, all normal to the new tangent: the next step's basis.
    u = q;
    t = t2;
    v = v2;
  }
  r.tangent_exponent = tangent_sum / iters;
  for (int c = 0; c < 5; ++c) r.normal_exponents.push_back(sums(c) / iters);
  std::sort(r.normal_exponents.begin(), r.normal_exponents.end(), std::greater<>());
  r.stable = r.normal_exponents.front() < 0.0;

  // The rotation number: the lift's mean advance, its whole turns from the spin about n.
  const double frac_turns = lift / iters / torus_two_pi;
  const Eigen::Vector3d w_A = w_o * y.front().tail<3>();
  const sim::State x0 = torus_encode(chart, y.front(), theta.front());
  Eigen::Quaterniond q0(x0[0], x0[1], x0[2], x0[3]);
  const double spin_turns = w_A.dot(q0.toRotationMatrix().col(2)) / w_o;  // omega_n T / 2 pi
  r.rotation_number = frac_turns + std::round(spin_turns - frac_turns);

  r.spin_advance = adv;

  // The pointing error over the torus: one orbit from each of 3M points of the circle.
  const int s = 3 * m;
  std::vector<double> mean_of(static_cast<std::size_t>(s));
  std::vector<double> max_of(static_cast<std::size_t>(s));
  std::vector<double> min_of(static_cast<std::size_t>(s));
  std::vector<double> cone_of(static_cast<std::size_t>(s));
  internal::parallel_for_nested(static_cast<std::size_t>(s), [&](std::size_t i) {
    const double ts = torus_two_pi * static_cast<double>(i) / s;
    const sim::Trajectory tr = map.orbit(Vec5(k.at(ts)), ts, o.samples_per_orbit);
    std::vector<double> err = sim::pointing_errors(tr, reference_L);
    err.erase(err.begin());  // the orbit's first sample is the last one's of the orbit before
    double sum = 0.0;
    for (double e : err) sum += e;
    mean_of[i] = sum / static_cast<double>(err.size());
    max_of[i] = *std::max_element(err.begin(), err.end());
    min_of[i] = *std::min_element(err.begin(), err.end());
    cone_of[i] = orbit_mean_cone(tr);
  });
  r.pointing_error_mean = birkhoff_mean(mean_of, orbit_theta);
  r.cone_mean = birkhoff_mean(cone_of, orbit_theta);
  r.pointing_error_max = *std::max_element(max_of.begin(), max_of.end());
  r.pointing_error_peak_to_peak = r.pointing_error_max - *std::min_element(min_of.begin(), min_of.end());
}

/// Newton from node values y on the chart, more nodes while needed, then the circle's
/// stability and statistics. r carries what was spent before.
InvariantTorus solve_torus(const sim::Plant& plant, const TorusChart& chart, std::vector<Vec5> y,
                           const Eigen::Vector3d& reference_L, const InvariantTorusOptions& o, InvariantTorus r) {
  const StroboscopicMap map(plant, chart, o);
  int m = static_cast<int>(y.size());
  std::vector<double> theta = torus_nodes(m);

  const double h = o.difference_step;
  NodeImages maps;
  bool resolved = false;
  while (true) {
    // Newton on the collocation equations y'(K(theta_j), theta_j) - K(theta_j') = 0.
    // The images first: from a settled state the fitted guess often meets the tolerance
    // already, and the differences (ten maps a node) are then not needed.
    maps = map_torus_nodes(map, y, theta, false, false, h);
    Eigen::VectorXd res;
    double worst = largest_collocation_residual(maps.image, TrigInterpolant(m, node_matrix(y)), &res);
    int it = 0;
    while (worst > o.tolerance && it < o.max_newton) {
      maps = map_torus_nodes(map, y, theta, true, false, h);  // the same images, with their differences
      const Eigen::MatrixXd jac = collocation_jacobian(maps, y);
      const Eigen::VectorXd step = -jac.partialPivLu().solve(res);
      // Backtrack while the largest residual does not fall.
      double lambda = 1.0;
      std::vector<Vec5> trial;
      NodeImages tm;
      double tw = std::numeric_limits<double>::infinity();
      for (int b = 0; b < 6; ++b, lambda *= 0.5) {
        trial = y;
        for (int j = 0; j < m; ++j) trial[static_cast<std::size_t>(j)] += lambda * step.segment<5>(5 * j);
        tm = map_torus_nodes(map, trial, theta, false, false, h);
        tw = largest_collocation_residual(tm.image, TrigInterpolant(m, node_matrix(trial)));
        if (std::isfinite(tw) && tw < worst) break;
      }
      ++it;
      ++r.newton_iterations;
      if (!(tw < worst)) break;
      y = trial;
      worst = largest_collocation_residual(tm.image, TrigInterpolant(m, node_matrix(y)), &res);
    }
    r.nodes = m;
    r.residual = worst;
    if (worst > o.tolerance) {
      r.termination = TorusTermination::newton_failed;
      r.message = fmt::format(
          "Newton stopped at a node residual {:.3g} (tolerance {:.3g}) with {} nodes after {} iterations: the torus may "
          "not be a graph over the spin angle, or may not exist here",
          worst, o.tolerance, m, it);
      r.rhs_evaluations += map.rhs();
      return r;
    }
    // The invariance error halfway between the nodes: is M enough?
    std::vector<double> mid(static_cast<std::size_t>(m));
    std::vector<Vec5> ymid(static_cast<std::size_t>(m));
    const TrigInterpolant k(m, node_matrix(y));
    for (int j = 0; j < m; ++j) {
      mid[static_cast<std::size_t>(j)] = torus_two_pi * (j + 0.5) / m;
      ymid[static_cast<std::size_t>(j)] = k.at(mid[static_cast<std::size_t>(j)]);
    }
    const NodeImages mm = map_torus_nodes(map, ymid, mid, false, false, h);
    r.off_node_error = largest_collocation_residual(mm.image, k);
    if (r.off_node_error <= o.off_node_tolerance) {
      resolved = true;
      break;
    }
    if (2 * m + 1 > o.max_nodes) break;
    const int m2 = 2 * m + 1;
    std::vector<double> theta2 = torus_nodes(m2);
    std::vector<Vec5> y2(static_cast<std::size_t>(m2));
    for (int j = 0; j < m2; ++j) y2[static_cast<std::size_t>(j)] = k.at(theta2[static_cast<std::size_t>(j)]);
    m = m2;
    theta.swap(theta2);
    y.swap(y2);
  }
  r.termination = resolved ? TorusTermination::converged : TorusTermination::not_resolved;
  r.message = resolved ? fmt::format("converged with {} nodes: residual {:.2g} at the nodes, {:.2g} between them", m,
                                     r.residual, r.off_node_error)
                       : fmt::format("converged at {} nodes, but the error between them, {:.2g}, is over {:.2g}", m,
                                     r.off_node_error, o.off_node_tolerance);
  finish_torus(plant, chart, map, y, theta, reference_L, o, r);
  r.rhs_evaluations += map.rhs();
  return r;
}

}  // namespace

InvariantTorus invariant_torus(const sim::Plant& plant, const sim::State& near_torus,
                               const Eigen::Vector3d& reference_L, const InvariantTorusOptions& o) {
  o.validate();
  const double w_o = plant.coefficients.orbit_rate;
  const TorusChart chart = torus_chart_at(near_torus, w_o);
  InvariantTorus r;
  r.reference_AC = Eigen::Quaterniond(chart.r_c);
  r.orbit_rate = w_o;

  // The first guess: the map's iterates from the given state, fitted.
  std::vector<CirclePoint> pts;
  {
    sim::IntegrationOptions io;
    io.duration_orbits = o.guess_orbits;
    io.samples_per_orbit = 1.0;
    io.relative_tolerance = o.relative_tolerance;
    io.absolute_tolerance = o.absolute_tolerance;
    const sim::Trajectory t = sim::simulate(plant, near_torus, io);
    for (const sim::Sample& s : t.samples) pts.push_back(torus_decode(chart, s.state));
    r.rhs_evaluations += t.rhs_calls;
  }
  return solve_torus(plant, chart, fitted_circle(pts, o.nodes), reference_L, o, std::move(r));
}

InvariantTorus invariant_torus_from(const sim::Plant& plant, const InvariantTorus& guess,
                                    const Eigen::Vector3d& reference_L, const InvariantTorusOptions& o) {
  o.validate();
  if (guess.y.size() < 5 || guess.y.size() % 2 == 0) {
    throw input_error(
        fmt::format("invariant_torus_from: the guess must have an odd number (>= 5) of nodes, got {}", guess.y.size()));
  }
  const TorusChart chart = torus_chart_of(guess.reference_AC, plant.coefficients.orbit_rate);
  InvariantTorus r;
  r.reference_AC = guess.reference_AC;
  r.orbit_rate = chart.w_o;
  return solve_torus(plant, chart, guess.y, reference_L, o, std::move(r));
}

TorusAverage torus_time_average(const sim::Plant& plant, const InvariantTorus& torus, const InvariantTorusOptions& o,
                                const std::function<double(const sim::Trajectory&)>& per_orbit) {
  o.validate();
  const std::size_t m = torus.y.size();
  if (torus.termination == TorusTermination::newton_failed || m < 5 || m % 2 == 0 || torus.theta.size() != m ||
      torus.spin_advance.size() != m) {
    throw input_error(fmt::format(
        "torus_time_average: the torus must have converged, with an odd number (>= 5) of nodes and their spin "
        "advances; got {} nodes, {} advances ({})",
        m, torus.spin_advance.size(), to_string(torus.termination)));
  }
  const TorusChart chart = torus_chart_of(torus.reference_AC, torus.orbit_rate);
  const StroboscopicMap map(plant, chart, o);
  const TrigInterpolant k(static_cast<int>(m), node_matrix(torus.y));
  const int s = 3 * static_cast<int>(m);
  std::vector<double> at(static_cast<std::size_t>(s));
  internal::parallel_for_nested(static_cast<std::size_t>(s), [&](std::size_t i) {
    const double ts = torus_two_pi * static_cast<double>(i) / s;
    at[i] = per_orbit(map.orbit(Vec5(k.at(ts)), ts, o.samples_per_orbit));
  });
  TorusAverage r;
  r.value = birkhoff_mean(at, circle_iterates(torus.spin_advance, o.lyapunov_iterates));
  r.rhs_evaluations = map.rhs();
  return r;
}

namespace {

/// The node values as one vector (5M) and back.
Eigen::VectorXd flat_nodes(const std::vector<Vec5>& y) {
  Eigen::VectorXd z(static_cast<Eigen::Index>(5 * y.size()));
  for (std::size_t j = 0; j < y.size(); ++j) z.segment<5>(static_cast<Eigen::Index>(5 * j)) = y[j];
  return z;
}

std::vector<Vec5> node_values(const Eigen::VectorXd& z, std::size_t m) {
  std::vector<Vec5> y(m);
  for (std::size_t j = 0; j < m; ++j) y[j] = z.segment<5>(static_cast<Eigen::Index>(5 * j));
  return y;
}

/// The weights of the arclength norm: 1/M on the node values, 1 on q.
Eigen::VectorXd arclength_weights(std::size_t m) {
  Eigen::VectorXd w = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(5 * m + 1), 1.0 / static_cast<double>(m));
  w(w.size() - 1) = 1.0;
  return w;
}

void check_arclength_torus(const InvariantTorus& t, const Eigen::VectorXd* v, const char* what) {
  const std::size_t m = t.y.size();
  if (m < 5 || m % 2 == 0) {
    throw input_error(fmt::format("{}: the torus must have an odd number (>= 5) of nodes, got {}", what, m));
  }
  if (v != nullptr && v->size() != static_cast<Eigen::Index>(5 * m + 1)) {
    throw input_error(
        fmt::format("{}: the tangent must have 5M + 1 = {} components, got {}", what, 5 * m + 1, v->size()));
  }
}

/// The collocation residuals of node values y at parameter p and, with `jacobian`, their
/// derivatives in (y, q): the maps' central differences in y, and in q by the plants at
/// p +- h parameter_scale.
struct ArclengthSystem {
  Eigen::VectorXd res;
  double worst = 0.0;
  Eigen::MatrixXd jac;  ///< 5M x (5M + 1)
  long rhs = 0;
};

ArclengthSystem arclength_system(const TorusFamily& f, const TorusChart& chart, const std::vector<Vec5>& y,
                                 const std::vector<double>& theta, double p, double scale, bool jacobian,
                                 const InvariantTorusOptions& o) {
  const int m = static_cast<int>(y.size());
  const double h = o.difference_step;
  const TrigInterpolant k(m, node_matrix(y));
  ArclengthSystem s;
  const sim::Plant plant = f.plant_at(p);
  const StroboscopicMap map(plant, chart, o);
  const NodeImages maps = map_torus_nodes(map, y, theta, jacobian, false, h);
  s.worst = largest_collocation_residual(maps.image, k, &s.res);
  s.rhs += map.rhs();
  if (!jacobian) return s;
  const auto n5 = static_cast<Eigen::Index>(5 * m);
  s.jac.resize(n5, n5 + 1);
  s.jac.leftCols(n5) = collocation_jacobian(maps, y);
  Eigen::VectorXd plus, minus;
  for (const double sign : {1.0, -1.0}) {
    const sim::Plant pp = f.plant_at(p + sign * h * scale);
    const StroboscopicMap mp(pp, chart, o);
    const NodeImages im = map_torus_nodes(mp, y, theta, false, false, h);
    (void)largest_collocation_residual(im.image, k, sign > 0.0 ? &plus : &minus);
    s.rhs += mp.rhs();
  }
  s.jac.col(n5) = (plus - minus) / (2.0 * h);
  return s;
}

/// The unit tangent from the Jacobian in (y, q), bordered by `orient`.
Eigen::VectorXd bordered_tangent(const Eigen::MatrixXd& jac, const Eigen::VectorXd& orient, const Eigen::VectorXd& w) {
  const Eigen::Index n = jac.cols();
  Eigen::MatrixXd a(n, n);
  a.topRows(n - 1) = jac;
  a.row(n - 1) = w.cwiseProduct(orient).transpose();
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  rhs(n - 1) = 1.0;
  Eigen::VectorXd t = a.partialPivLu().solve(rhs);
  return t / std::sqrt(t.dot(w.cwiseProduct(t)));
}

}  // namespace

Eigen::VectorXd torus_branch_point(const InvariantTorus& t, double p, double parameter_scale) {
  Eigen::VectorXd z(static_cast<Eigen::Index>(5 * t.y.size() + 1));
  z.head(z.size() - 1) = flat_nodes(t.y);
  z(z.size() - 1) = p / parameter_scale;
  return z;
}

Eigen::VectorXd torus_branch_tangent(const TorusFamily& family, const InvariantTorus& at, double p,
                                     double parameter_scale, const Eigen::VectorXd& orient,
                                     const InvariantTorusOptions& o) {
  o.validate();
  check_arclength_torus(at, &orient, "torus_branch_tangent");
  check_torus_option("parameter_scale", std::abs(parameter_scale), 1e-300, 1e300);
  const std::size_t m = at.y.size();
  const TorusChart chart = torus_chart_of(at.reference_AC, at.orbit_rate);
  const ArclengthSystem s =
      arclength_system(family, chart, at.y, torus_nodes(static_cast<int>(m)), p, parameter_scale, true, o);
  return bordered_tangent(s.jac, orient, arclength_weights(m));
}

TorusArclengthPoint torus_arclength_step(const TorusFamily& family, const InvariantTorus& from, double p_from,
                                         const Eigen::VectorXd& tangent, double ds, double parameter_scale, bool finish,
                                         const InvariantTorusOptions& o) {
  o.validate();
  check_arclength_torus(from, &tangent, "torus_arclength_step");
  check_torus_option("parameter_scale", std::abs(parameter_scale), 1e-300, 1e300);
  check_torus_option("ds", std::abs(ds), 0.0, 1e3);
  const std::size_t m = from.y.size();
  const auto n5 = static_cast<Eigen::Index>(5 * m);
  const std::vector<double> theta = torus_nodes(static_cast<int>(m));
  const TorusChart chart = torus_chart_of(from.reference_AC, from.orbit_rate);
  const Eigen::VectorXd w = arclength_weights(m);
  const Eigen::VectorXd wt = w.cwiseProduct(tangent);

  Eigen::VectorXd z0(n5 + 1);
  z0.head(n5) = flat_nodes(from.y);
  z0(n5) = p_from / parameter_scale;
  Eigen::VectorXd z = z0 + ds * tangent;  // the predictor
  TorusArclengthPoint out;
  InvariantTorus& r = out.torus;
  r.reference_AC = from.reference_AC;
  r.orbit_rate = from.orbit_rate;
  long rhs = 0;
  double first_worst = -1.0;
  ArclengthSystem sys;
  bool converged = false;
  for (int it = 0; it <= o.max_newton; ++it) {
    sys = arclength_system(family, chart, node_values(z.head(n5), m), theta, z(n5) * parameter_scale, parameter_scale,
                           false, o);
    rhs += sys.rhs;
    const double g = wt.dot(z - z0) - ds;
    if (!std::isfinite(sys.worst)) break;
    if (sys.worst <= o.tolerance && std::abs(g) <= o.tolerance) {
      converged = true;
      break;
    }
    if (first_worst < 0.0) first_worst = sys.worst;
    if (sys.worst > 1e3 * std::max(first_worst, o.tolerance) || it == o.max_newton) break;
    sys = arclength_system(family, chart, node_values(z.head(n5), m), theta, z(n5) * parameter_scale, parameter_scale,
                           true, o);
    rhs += sys.rhs;
    Eigen::MatrixXd a(n5 + 1, n5 + 1);
    a.topRows(n5) = sys.jac;
    a.row(n5) = wt.transpose();
    Eigen::VectorXd b(n5 + 1);
    b.head(n5) = -sys.res;
    b(n5) = -g;
    z += a.partialPivLu().solve(b);
    ++out.iterations;
  }
  out.parameter = z(n5) * parameter_scale;
  r.nodes = static_cast<int>(m);
  r.newton_iterations = out.iterations;
  r.residual = sys.worst;
  if (!converged) {
    r.termination = TorusTermination::newton_failed;
    r.message = out.message = fmt::format(
        "the pseudo-arclength corrector stopped at a node residual {:.3g} (tolerance {:.3g}) after {} iterations",
        sys.worst, o.tolerance, out.iterations);
    r.rhs_evaluations = rhs;
    return out;
  }
  out.converged = true;
  const std::vector<Vec5> y = node_values(z.head(n5), m);
  // The tangent at the converged point, bordered by the step's.
  const ArclengthSystem at = arclength_system(family, chart, y, theta, out.parameter, parameter_scale, true, o);
  rhs += at.rhs;
  out.tangent = bordered_tangent(at.jac, tangent, w);

  const sim::Plant plant = family.plant_at(out.parameter);
  const StroboscopicMap map(plant, chart, o);
  // Is M still enough? The invariance error halfway between the nodes.
  {
    std::vector<double> mid(m);
    std::vector<Vec5> ymid(m);
    const TrigInterpolant k(static_cast<int>(m), node_matrix(y));
    for (std::size_t j = 0; j < m; ++j) {
      mid[j] = torus_two_pi * (static_cast<double>(j) + 0.5) / static_cast<double>(m);
      ymid[j] = k.at(mid[j]);
    }
    const NodeImages mm = map_torus_nodes(map, ymid, mid, false, false, o.difference_step);
    r.off_node_error = largest_collocation_residual(mm.image, k);
  }
  const bool resolved = r.off_node_error <= o.off_node_tolerance;
  r.termination = resolved ? TorusTermination::converged : TorusTermination::not_resolved;
  r.message = out.message = fmt::format(
      "pseudo-arclength step: {} with {} nodes after {} iterations: residual {:.2g} at the nodes, {:.2g} "
      "between them",
      resolved ? "converged" : "converged at the nodes only", m, out.iterations, r.residual, r.off_node_error);
  if (finish) {
    finish_torus(plant, chart, map, y, theta, family.reference_at(out.parameter), o, r);
  } else {
    r.theta = theta;
    r.y = y;
  }
  r.rhs_evaluations = rhs + map.rhs();
  return out;
}

}  // namespace sailcone::periodic
