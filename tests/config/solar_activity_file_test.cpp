// Reading a solar-activity profile from a file (config/solar_activity_file): the table read is
// the one the model parses from the same text, and an unreadable file is refused naming the key.
#include "sailcone/config/solar_activity_file.hpp"

#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"

namespace sailcone::config {
namespace {

TEST(SolarActivityFile, TheFileReadsAsTheModelParsesItsText) {
  const std::string text =
      "# a test table\nmonth,ap,f107,f107a\n2030-01,10,120,118\n2030-02,12,125,121\n2030-03,9,130,124\n";
  const auto dir = test::fresh_dir("solar_file");
  const std::string path = (dir / "table.csv").string();
  std::ofstream(path, std::ios::binary) << text;
  const auto read = load_solar_activity_profile(path, "environment.solar_activity.profile");
  const atmosphere::SolarActivityProfile parsed = atmosphere::parse_solar_activity_profile(text, path, "k");
  ASSERT_EQ(read->months.size(), parsed.months.size());
  for (std::size_t i = 0; i < parsed.months.size(); ++i) {
    EXPECT_EQ(read->months[i].jd, parsed.months[i].jd);
    EXPECT_EQ(read->months[i].activity.f107, parsed.months[i].activity.f107);
    EXPECT_EQ(read->months[i].activity.ap, parsed.months[i].activity.ap);
  }
  EXPECT_EQ(read->name, path);
}

TEST(SolarActivityFile, AnUnreadableFileIsRefusedNamingTheKey) {
  try {
    (void)load_solar_activity_profile("/nonexistent/table.csv", "environment.solar_activity.profile");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("environment.solar_activity.profile: cannot read", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace sailcone::config
