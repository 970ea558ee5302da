// Eq. (70): tau_c2 = k_n (n x n_o)|n . n_o|, and the k_n = 2 k_p convention (docs/corrections.md §9).
#include "sailcone/control/potential_control.hpp"

#include <gtest/gtest.h>

namespace sailcone::control {
namespace {

TEST(PotentialControl, GainConvention) {
  EXPECT_EQ(kn_from_kp(2e-5), 4e-5);
  EXPECT_EQ(kp_from_kn(4e-5), 2e-5);
}

TEST(PotentialControl, TorqueOfEquationSeventy) {
  const Eigen::Vector3d n_o(0.0, 0.0, 1.0);
  EXPECT_LT(control_torque_L(n_o, n_o, 1e-4).norm(), 1e-20);  // none at the target
  // 30 deg off in the r-o plane: |n x n_o| = sin 30, |n . n_o| = cos 30, about -v (toward n_o).
  const double a = 0.5235987755982988;
  const Eigen::Vector3d n(std::sin(a), 0.0, std::cos(a));
  const Eigen::Vector3d t = control_torque_L(n, n_o, 1e-4);
  EXPECT_NEAR(t.x(), 0.0, 1e-20);
  EXPECT_NEAR(t.y(), -1e-4 * std::sin(a) * std::cos(a), 1e-18);
  EXPECT_NEAR(t.z(), 0.0, 1e-20);
  // |n . n_o| makes the torque the same for the antipodal half.
  EXPECT_NEAR(control_torque_L(-n, n_o, 1e-4).y(), 1e-4 * std::sin(a) * std::cos(a), 1e-18);
}

}  // namespace
}  // namespace sailcone::control
