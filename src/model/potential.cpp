#include "sailcone/model/potential.hpp"

#include <cmath>

namespace sailcone::model {

namespace {
double sign_of(double x, int forced) {
  if (forced != 0) return static_cast<double>(forced);
  return x >= 0.0 ? 1.0 : -1.0;
}
const Eigen::Vector3d r_L{1.0, 0.0, 0.0};
const Eigen::Vector3d v_L{0.0, 1.0, 0.0};
const Eigen::Vector3d o_L{0.0, 0.0, 1.0};
}  // namespace

void Potential::add(TermKind kind, const Eigen::Vector3d& axis_L, double gain) {
  terms.at(count) = {kind, axis_L, gain};
  ++count;
}

double Potential::value(const Eigen::Vector3d& n, const Branch& b) const {
  double u = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const PotentialTerm& t = terms[i];
    const double x = t.axis_L.dot(n);
    switch (t.kind) {
      case TermKind::signed_quadratic:
        u += 0.5 * t.gain * (1.0 - sign_of(x, b.sign[i]) * x * x);
        break;
      case TermKind::quadratic:
        u += 0.5 * t.gain * x * x;
        break;
      case TermKind::linear:
        u += t.gain * x;
        break;
    }
  }
  return u;
}

Eigen::Vector3d term_torque(const PotentialTerm& t, const Eigen::Vector3d& n, int forced_sign) {
  return t.axis_L.cross(n) * [&] {
    const double x = t.axis_L.dot(n);
    switch (t.kind) {
      case TermKind::signed_quadratic:
        return -t.gain * sign_of(x, forced_sign) * x;  // -k|x| on the actual branch
      case TermKind::quadratic:
        return t.gain * x;
      case TermKind::linear:
        return t.gain;
    }
    return 0.0;
  }();
}

Eigen::Matrix3d term_torque_jacobian(const PotentialTerm& t, const Eigen::Vector3d& n, int forced_sign) {
  const double x = t.axis_L.dot(n);
  double f = 0.0;      // tau = f(x) a x n
  double slope = 0.0;  // f'(x)
  switch (t.kind) {
    case TermKind::signed_quadratic:
      slope = -t.gain * sign_of(x, forced_sign);
      f = slope * x;
      break;
    case TermKind::quadratic:
      slope = t.gain;
      f = t.gain * x;
      break;
    case TermKind::linear:
      f = t.gain;
      break;
  }
  Eigen::Matrix3d across;  // [a]x: a x v = across v
  across << 0.0, -t.axis_L.z(), t.axis_L.y(), t.axis_L.z(), 0.0, -t.axis_L.x(), -t.axis_L.y(), t.axis_L.x(), 0.0;
  return f * across + slope * t.axis_L.cross(n) * t.axis_L.transpose();
}

Eigen::Matrix3d Potential::torque_jacobian(const Eigen::Vector3d& n, const Branch& b) const {
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < count; ++i) j += term_torque_jacobian(terms[i], n, b.sign[i]);
  return j;
}

Eigen::Vector3d Potential::torque(const Eigen::Vector3d& n, const Branch& b) const {
  Eigen::Vector3d tau = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < count; ++i) tau += term_torque(terms[i], n, b.sign[i]);
  return tau;
}

Eigen::Vector3d Potential::gradient(const Eigen::Vector3d& n, const Branch& b) const {
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < count; ++i) {
    const PotentialTerm& t = terms[i];
    const double x = t.axis_L.dot(n);
    switch (t.kind) {
      case TermKind::signed_quadratic:
        g -= t.gain * sign_of(x, b.sign[i]) * x * t.axis_L;
        break;
      case TermKind::quadratic:
        g += t.gain * x * t.axis_L;
        break;
      case TermKind::linear:
        g += t.gain * t.axis_L;
        break;
    }
  }
  return g;
}

Eigen::Matrix3d Potential::hessian(const Eigen::Vector3d& n, const Branch& b) const {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < count; ++i) {
    const PotentialTerm& t = terms[i];
    const Eigen::Matrix3d aa = t.axis_L * t.axis_L.transpose();
    switch (t.kind) {
      case TermKind::signed_quadratic:
        h -= t.gain * sign_of(t.axis_L.dot(n), b.sign[i]) * aa;
        break;
      case TermKind::quadratic:
        h += t.gain * aa;
        break;
      case TermKind::linear:
        break;
    }
  }
  return h;
}

Eigen::Vector3d Potential::sphere_gradient(const Eigen::Vector3d& n, const Branch& b) const {
  const Eigen::Vector3d g = gradient(n, b);
  return g - n.dot(g) * n;
}

Eigen::Matrix3d Potential::sphere_hessian(const Eigen::Vector3d& n, const Branch& b) const {
  const Eigen::Matrix3d p = Eigen::Matrix3d::Identity() - n * n.transpose();
  return p * hessian(n, b) * p - n.dot(gradient(n, b)) * p;
}

void add_environment_terms(Potential& u, const Coefficients& k, const Eigen::Vector3d& s_L) {
  u.add(TermKind::signed_quadratic, v_L, k.tau_am);
  u.add(TermKind::signed_quadratic, s_L, k.tau_sm);
  u.add(TermKind::quadratic, r_L, 3.0 * k.tau_gm());
}

Potential environment_potential(const Coefficients& k, const Eigen::Vector3d& s_L) {
  Potential u;
  add_environment_terms(u, k, s_L);
  return u;
}

Potential effective_potential_terms(const Coefficients& k, const Eigen::Vector3d& s_L, double omega_n) {
  Potential u = environment_potential(k, s_L);
  const double w_o = k.orbit_rate;
  u.add(TermKind::quadratic, o_L, w_o * w_o * k.inertia_transverse);
  u.add(TermKind::linear, o_L, -w_o * omega_n * k.inertia_normal);
  return u;
}

}  // namespace sailcone::model
