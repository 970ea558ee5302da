// Benettin's method against flows whose largest exponent is known in closed form.
#include "sailcone/numeric/lyapunov_exponent.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace sailcone::numeric {
namespace {

TEST(LyapunovExponent, ALinearFlowsExponentIsItsLargestEigenvalue) {
  // x' = A x over one unit of time: exp(A) with eigenvalues 0.3, -0.5, -2: the exponent is 0.3
  // per interval, whatever the start direction's mix. From the fixed point 0 (elsewhere the
  // reference itself grows until d0 is below its rounding).
  Eigen::Matrix3d a;
  a << 0.3, 1.0, 0.0, 0.0, -0.5, 2.0, 0.0, 0.0, -2.0;
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d term = Eigen::Matrix3d::Identity();
  for (int k = 1; k < 30; ++k) {
    term = term * a / k;
    m += term;
  }
  const auto flow = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return m * x; };
  LyapunovOptions o;
  o.intervals = 200;
  const LyapunovEstimate e = largest_lyapunov_exponent(flow, Eigen::Vector3d::Zero(), o);
  EXPECT_NEAR(e.exponent, 0.3, 0.02);  // the transient of the first intervals: ~ ln(mix) / 200
  EXPECT_NEAR(e.running.back(), e.exponent, 1e-15);
  EXPECT_EQ(e.running.size(), 200U);
}

TEST(LyapunovExponent, TheLogisticMapAtFourHasLn2) {
  // x -> 4 x (1 - x): exponent ln 2 per step (Ulam's conjugacy to the tent map).
  const auto flow = [](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    Eigen::VectorXd y(1);
    y(0) = 4.0 * x(0) * (1.0 - x(0));
    return y;
  };
  LyapunovOptions o;
  o.intervals = 20000;
  o.separation = 1e-10;
  Eigen::VectorXd x0(1);
  x0(0) = 0.1234567;
  const LyapunovEstimate e = largest_lyapunov_exponent(flow, x0, o);
  EXPECT_NEAR(e.exponent, std::log(2.0), 0.02);
  EXPECT_NEAR(e.exponent_first_half, std::log(2.0), 0.03);
}

TEST(LyapunovExponent, ARotationIsNeutralAndAProjectionRemovesTheOffManifoldDirection) {
  // A rotation of the unit circle by 1 rad: distances neither grow nor shrink (exponent 0).
  const double c = std::cos(1.0), s = std::sin(1.0);
  const auto flow = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    Eigen::VectorXd y(2);
    y << c * x(0) - s * x(1), s * x(0) + c * x(1);
    return y;
  };
  const auto project = [](const Eigen::VectorXd& x) -> Eigen::VectorXd { return x.normalized(); };
  Eigen::VectorXd x0(2);
  x0 << 1.0, 0.0;
  LyapunovOptions o;
  o.intervals = 50;
  EXPECT_NEAR(largest_lyapunov_exponent(flow, x0, o, project).exponent, 0.0, 1e-6);
  // On the manifold r = 1 the flow contracts a by e per interval (exponent -1); off it, r is
  // neutral (as a quaternion's norm is for attitude dynamics). Without the projection the
  // neutral direction wins (0); with it the estimate is the manifold's -1.
  const auto contract = [](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    Eigen::VectorXd y(2);
    y << x(0) / std::exp(1.0), x(1);
    return y;
  };
  const auto onto = [](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    Eigen::VectorXd y(2);
    y << x(0), 1.0;
    return y;
  };
  Eigen::VectorXd a0(2);
  a0 << 0.5, 1.0;
  EXPECT_NEAR(largest_lyapunov_exponent(contract, a0, o).exponent, 0.0, 0.02);  // the first intervals: -0.28 / 50
  EXPECT_NEAR(largest_lyapunov_exponent(contract, a0, o, onto).exponent, -1.0, 1e-6);
}

TEST(LyapunovExponent, BadOptionsAreRefusedNamingTheField) {
  const auto flow = [](const Eigen::VectorXd& x) -> Eigen::VectorXd { return x; };
  LyapunovOptions o;
  o.separation = 0.0;
  try {
    (void)largest_lyapunov_exponent(flow, Eigen::Vector2d(1.0, 0.0), o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'separation' must be in (0, 1e-2], got 0"), std::string::npos) << e.what();
  }
  o = {};
  o.intervals = 1;
  EXPECT_THROW((void)largest_lyapunov_exponent(flow, Eigen::Vector2d(1.0, 0.0), o), std::invalid_argument);
}

}  // namespace
}  // namespace sailcone::numeric
