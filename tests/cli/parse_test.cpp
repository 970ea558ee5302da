// Flag values as the command line reads them: angles in rad with pi exact, or in degrees
// (issue 14: "--phi accepts pi exactly", "--beta-deg, --phi-deg"); every bad value refused
// naming the flag and the value.
#include "sailcone/cli/parse.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "sailcone/constants.hpp"

namespace sailcone::cli {
namespace {

std::string angle_error(const std::string& text) {
  try {
    (void)parse_angle("--phi", text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no throw";
}

TEST(Parse, AnglesTakePiExactlyAndItsMultiples) {
  const double pi = constants::pi;
  EXPECT_EQ(parse_angle("--phi", "pi"), pi);  // exactly the double nearest pi
  EXPECT_EQ(parse_angle("--phi", "-pi"), -pi);
  EXPECT_EQ(parse_angle("--phi", "+pi"), pi);
  EXPECT_EQ(parse_angle("--phi", "pi/2"), pi / 2.0);
  EXPECT_EQ(parse_angle("--phi", "2pi"), 2.0 * pi);
  EXPECT_EQ(parse_angle("--phi", "3*pi/4"), 3.0 * pi / 4.0);
  EXPECT_EQ(parse_angle("--phi", "0.524"), 0.524);
  EXPECT_EQ(parse_angle_deg("--phi-deg", "180"), pi);
  EXPECT_EQ(parse_angle_deg("--beta-deg", "30"), 30.0 * constants::rad_per_deg);
}

TEST(Parse, BadAnglesNameTheFlagAndTheValue) {
  const std::string pi_form =
      "--phi: must be a finite number (rad) or a multiple of pi such as pi, -pi, pi/2, 3*pi/4, got ";
  EXPECT_EQ(angle_error("pie"), pi_form + "'pie'");
  EXPECT_EQ(angle_error("pi/0"), pi_form + "'pi/0'");
  EXPECT_EQ(angle_error("xpi"), pi_form + "'xpi'");
  EXPECT_EQ(angle_error("nan"), "--phi: must be a finite number (rad, or a multiple of pi such as pi/2), got 'nan'");
  EXPECT_EQ(angle_error("1e999"),
            "--phi: must be a finite number (rad, or a multiple of pi such as pi/2), got '1e999'");
  EXPECT_THROW((void)parse_angle_deg("--phi-deg", "inf"), std::invalid_argument);
}

}  // namespace
}  // namespace sailcone::cli
