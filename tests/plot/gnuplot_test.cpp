// The shared plot helpers: enhanced-text escaping keeps "k_n" as written (checked in the SVG
// gnuplot actually writes, not only in the script), titles wrap between words and are never
// cut inside a parenthesis, and the palettes are the published ones.
#include "sailcone/plot/gnuplot.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"

namespace sailcone::plot {
namespace {

namespace fs = std::filesystem;

TEST(Gnuplot, EnhancedTextEscapesMarkup) {
  EXPECT_EQ(enhanced_safe_text("k_n"), "k\\\\_n");
  EXPECT_EQ(enhanced_safe_text("a^b {c} @d &e ~f"), "a\\\\^b \\\\{c\\\\} \\\\@d \\\\&e \\\\~f");
  EXPECT_EQ(enhanced_safe_text("say \"hi\"\nnow\\"), "say 'hi' now ");
  EXPECT_EQ(noenhanced_safe_text("k_n \"x\""), "k_n 'x'");
}

TEST(Gnuplot, TitlesWrapBetweenWordsAndCloseTheirParentheses) {
  EXPECT_EQ(wrapped_title("short title"), "short title");
  // The description that was cut at "toward III.A.2+ (0" (Fig. 7's config).
  const std::string fig7 =
      "Fig. 7: Fig. 6 plus the control potential, k_n = 1e-4 N m/rad toward III.A.2+ (0.5236 rad, 0 rad), "
      "started at the type I.A equilibrium; the paper's parking orbit";
  const std::string t = wrapped_title(fig7, 60, 2);
  const auto nl = t.find("\\n");
  ASSERT_NE(nl, std::string::npos) << t;
  EXPECT_EQ(t.find("\\n", nl + 2), std::string::npos) << "two lines at most: " << t;
  EXPECT_NE(t.find("k\\\\_n"), std::string::npos) << t;
  EXPECT_EQ(t.substr(t.size() - 4), " …") << t;
  const std::string second = t.substr(nl + 2);
  EXPECT_EQ(std::count(second.begin(), second.end(), '('), std::count(second.begin(), second.end(), ')')) << t;
  // A single line keeps everything when it fits.
  EXPECT_EQ(wrapped_title(fig7, 400, 1).find("…"), std::string::npos);
}

TEST(Gnuplot, ViridisRunsFromPurpleToYellow) {
  const std::string p(viridis_palette());
  EXPECT_NE(p.find("0 '#440154'"), std::string::npos);
  EXPECT_NE(p.find("10 '#FDE725'"), std::string::npos);
}

TEST(Gnuplot, UnderscoresReachTheFigureAsWritten) {
  const fs::path dir = test::fresh_dir("gnuplot");
  run_gnuplot_two_outputs(
      [](const fs::path& png, const fs::path& svg) {
        return std::string(embedded_plot_style()) + "set title \"" + enhanced_safe_text("omega_no / omega_o") + "\"\n" +
               png_and_svg_passes("plot x notitle\n", png, svg, 400, 300, 400, 300);
      },
      dir / "t.png", dir / "t.svg");
  // gnuplot's SVG writes each text run as it is drawn: "omega_no" must be one run, not
  // "omega" with a subscript "n" followed by "o".
  EXPECT_NE(test::slurp(dir / "t.svg").find("omega_no"), std::string::npos);
  EXPECT_TRUE(plot_file_complete(dir / "t.png"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sailcone::plot

namespace sailcone::plot {
namespace {

TEST(Gnuplot, ATitleKeepsItsHeadWholeAndPutsTheDescriptionUnderIt) {
  // Issue 31 item 6: titles were "head: description" cut with an ellipsis; the head is now never
  // cut and the description goes under it, smaller, each line in its own size group.
  const std::string d(300, 'x');
  const std::string words = "one two three four five six seven eight nine ten";
  EXPECT_EQ(titled("Torques", ""), "Torques");
  EXPECT_EQ(titled("Torques", "Fig. 5"), "Torques\\n{/*0.8 Fig. 5}");
  const std::string t = titled("Torques", words, 20);
  EXPECT_EQ(t.substr(0, 7), "Torques");
  EXPECT_EQ(std::count(t.begin(), t.end(), '{'), 2);  // two lines, two groups
  EXPECT_NE(t.find("…}"), std::string::npos);         // cut: says so
  EXPECT_EQ(t.find("eight"), std::string::npos);
}

}  // namespace
}  // namespace sailcone::plot
