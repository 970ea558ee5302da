// The report page: text is escaped, an SVG loses its XML prolog and gets ids of its own (two
// gnuplot figures define the same pattern ids), and the page counts its figures.
#include "sailcone/output/html_report.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace sailcone::output {
namespace {

TEST(HtmlReport, EscapesTextAndInlinesFiguresWithTheirOwnIds) {
  HtmlReport h("k_n < 2 & \"x\"");
  h.section("A & B");
  h.paragraph("1 < 2");
  h.table({"x [m]"}, {{"<b>"}});
  const std::string svg =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE svg>\n<svg><defs><pattern id='gpPat1'/></defs>"
      "<rect fill='url(#gpPat1)'/><use href=\"#gpPat1\"/></svg>";
  h.figure(svg, "first");
  h.figure(svg, "second");
  const std::string page = h.html();
  EXPECT_NE(page.find("<title>k_n &lt; 2 &amp; &quot;x&quot;</title>"), std::string::npos);
  EXPECT_NE(page.find("<h2>A &amp; B</h2>"), std::string::npos);
  EXPECT_NE(page.find("<td>&lt;b&gt;</td>"), std::string::npos);
  EXPECT_EQ(page.find("<?xml"), std::string::npos);
  EXPECT_EQ(page.find("DOCTYPE svg"), std::string::npos);
  EXPECT_NE(page.find("<pattern id='f1-gpPat1'/>"), std::string::npos);
  EXPECT_NE(page.find("fill='url(#f2-gpPat1)'"), std::string::npos);
  EXPECT_NE(page.find("href=\"#f2-gpPat1\""), std::string::npos);
  EXPECT_NE(page.find("data-figures=\"2\""), std::string::npos);
  EXPECT_EQ(h.figures(), 2u);
  EXPECT_THROW(h.figure("no figure here", "x"), std::invalid_argument);
}

}  // namespace
}  // namespace sailcone::output

namespace sailcone::output {
namespace {

TEST(HtmlReport, InlinedFiguresShowTextOfAtLeastElevenPixels) {
  // Issue 31 item 13: an SVG 1100 wide drawn in the 1218 px column shows font-size 9 at 9.97 px;
  // raised to 11 / (1218 / 1100) = 9.93, it shows at 11 px. Larger text is left alone.
  const std::string svg =
      "<svg viewBox=\"0 0 1100 700\"><g font-size=\"9.00\"><text>a</text></g>"
      "<g font-size=\"12.00\"><text>b</text></g></svg>";
  const std::string out = with_legible_text(svg, 1218.0, 11.0);
  EXPECT_NE(out.find("font-size=\"9.93\""), std::string::npos) << out;
  EXPECT_NE(out.find("font-size=\"12.00\""), std::string::npos);
  // A figure wider than the column is drawn smaller: its floor is higher.
  EXPECT_NE(with_legible_text("<svg viewBox=\"0 0 2436 900\"><g font-size=\"10.4\"></g></svg>", 1218.0, 11.0)
                .find("font-size=\"22.00\""),
            std::string::npos);
  HtmlReport h("t");
  h.figure(svg, "c");
  EXPECT_EQ(h.html().find("font-size=\"9.00\""), std::string::npos);
}

TEST(HtmlReport, TheVerdictComesFirstAndLinksAreEscaped) {
  HtmlReport h("t");
  h.section("First section");
  h.verdict("stable <margin x2>");
  h.links({{"model & corrections", "doc/a b.md"}});
  const std::string page = h.html();
  EXPECT_LT(page.find("<p class=\"verdict\">stable &lt;margin x2&gt;</p>"), page.find("First section"));
  EXPECT_NE(page.find("<a href=\"doc/a b.md\">model &amp; corrections</a>"), std::string::npos);
  EXPECT_EQ(page.find("<h2>First section</h2>"), page.rfind("<h2>First section</h2>"));  // once
}

}  // namespace
}  // namespace sailcone::output
