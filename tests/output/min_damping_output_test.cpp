// min_damping.csv and its document give each rotation in degrees as the user wrote it: the
// round trip through radians no longer leaves -6.000000000000001 for -6 (issue 31 item 9).
#include "sailcone/output/min_damping_output.hpp"

#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "sailcone/constants.hpp"

namespace sailcone::output {
namespace {

TEST(MinDampingOutput, RotationsReadInDegreesAsGiven) {
  MinDampingResult r{};
  for (const double deg : {-6.0, -1.5, 0.0, 0.1, 179.9}) {
    MinDampingPoint p{};
    p.misalign_rotation = deg * constants::rad_per_deg;
    p.status = MinDampingStatus::located;
    p.damping_gain_min = 1e-3;
    p.loss = "hopf";
    r.points.push_back(p);
  }
  std::ostringstream csv;
  write_min_damping_csv(csv, r);
  const std::string t = csv.str();
  EXPECT_NE(t.find("\n-6,0.001,"), std::string::npos) << t;
  EXPECT_NE(t.find("\n-1.5,"), std::string::npos) << t;
  EXPECT_NE(t.find("\n0.1,"), std::string::npos) << t;
  EXPECT_NE(t.find("\n179.9,"), std::string::npos) << t;
  EXPECT_EQ(t.find("000000000"), std::string::npos) << t;
}

}  // namespace
}  // namespace sailcone::output
