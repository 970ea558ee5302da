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
