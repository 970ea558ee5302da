// The uncertainty box file of the robust gain: relative and absolute bounds, and errors
// with the key path.
#include "sailcone/config/uncertainty_config.hpp"

#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace sailcone::config {
namespace {

using nlohmann::json;
const std::array<double, 6> nominal{1e-5, 1e-5, 10.0, 6.0, 1e-3, -1e-3};

std::string uncertainty_error_of(const std::string& text) {
  try {
    (void)parse_uncertainty(json::parse(text), nominal);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Uncertainty, RelativeAndAbsoluteBounds) {
  const auto b = parse_uncertainty(json::parse(R"({"tau_am": {"relative": 0.2}, "spin": {"relative": 0.1},
      "orbit_rate": {"min": 0.99e-3, "max": 1.01e-3}})"),
                                   nominal);
  EXPECT_DOUBLE_EQ(b.lower[0], 0.8e-5);
  EXPECT_DOUBLE_EQ(b.upper[0], 1.2e-5);
  EXPECT_DOUBLE_EQ(b.lower[5], -1.1e-3);  // negative spin: bounds ordered
  EXPECT_DOUBLE_EQ(b.upper[5], -0.9e-3);
  EXPECT_DOUBLE_EQ(b.lower[4], 0.99e-3);
  EXPECT_EQ(b.lower[2], 10.0);  // absent: exact
  const auto r = parse_uncertainty(json::parse(R"({"spin": {"min_ratio": -1.1, "max_ratio": -0.9}})"), nominal);
  EXPECT_DOUBLE_EQ(r.lower[5], -1.1e-3);
}

TEST(Uncertainty, ANonNumberIsShownAsReceived) {
  EXPECT_EQ(uncertainty_error_of(R"({"tau_am": {"relative": "ten"}})"),
            "uncertainty.tau_am.relative: must be a number, got a string \"ten\"");
}

TEST(Uncertainty, BadBoxesAreRefused) {
  EXPECT_EQ(uncertainty_error_of(R"({"tau_gm": {"relative": 0.1}})"),
            "uncertainty.tau_gm: unknown key; did you mean 'tau_am'?");
  EXPECT_EQ(uncertainty_error_of(R"({"tau_am": {"relative": 1.5}})"),
            "uncertainty.tau_am.relative: must be in [0, 1), got 1.5");
  EXPECT_EQ(uncertainty_error_of(R"({"tau_am": {"relativ": 0.1}})"),
            "uncertainty.tau_am.relativ: unknown key; did you mean 'relative'?");
  EXPECT_EQ(uncertainty_error_of(R"({"tau_am": {"min": 2e-5, "max": 3e-5}})"),
            "uncertainty.tau_am: the box [2e-05, 3e-05] N m must contain the nominal value 1e-05");
  EXPECT_EQ(uncertainty_error_of(R"({"orbit_rate": {"min": 2e-3, "max": 1e-3}})"),
            "uncertainty.orbit_rate: min must be <= max, got [0.002, 0.001] rad/s");
  // a box reaching I_n > 2 I_T is no longer refused: it is intersected (control::coefficient_box)
  EXPECT_EQ(uncertainty_error_of(R"({"inertia_normal": {"relative": 0.5}})"), "");
  EXPECT_EQ(uncertainty_error_of(R"({"tau_am": 3})"),
            "uncertainty.tau_am: must be an object with \"relative\", or \"min\" and \"max\"");
  EXPECT_EQ(uncertainty_error_of("[1]"), "uncertainty: must be a JSON object, got an array");
}

}  // namespace
}  // namespace sailcone::config
