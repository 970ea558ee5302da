#include "sailcone/output/html_report.hpp"
#include "sailcone/exceptions.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace sailcone::output {

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out.append("&amp;");
        break;
      case '<':
        out.append("&lt;");
        break;
      case '>':
        out.append("&gt;");
        break;
      case '"':
        out.append("&quot;");
        break;
      default:
        out.push_back(c);
    }
  }
  return out;
}

std::string prefixed_ids(std::string_view svg, std::string_view prefix) {
  // Each marker is followed by an id: id="x", id='x', url(#x), href="#x", href='#x'.
  static constexpr std::string_view markers[] = {" id=\"", " id='", "url(#", "href=\"#", "href='#"};
  std::string out;
  out.reserve(svg.size() + svg.size() / 50);
  std::size_t i = 0;
  while (i < svg.size()) {
    std::size_t best = std::string_view::npos, len = 0;
    for (const std::string_view m : markers) {
      const std::size_t at = svg.find(m, i);
      if (at < best) best = at, len = m.size();
    }
    if (best == std::string_view::npos) {
      out.append(svg.substr(i));
      break;
    }
    out.append(svg.substr(i, best + len - i));
    out.append(prefix);
    i = best + len;
  }
  return out;
}

HtmlReport::HtmlReport(std::string title) : title_(std::move(title)) {}

void HtmlReport::section(std::string_view heading) {
  body_ += fmt::format("<h2>{}</h2>\n", html_escape(heading));
}

void HtmlReport::paragraph(std::string_view text) {
  body_ += fmt::format("<p>{}</p>\n", html_escape(text));
}

void HtmlReport::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  body_ += "<table>\n<thead><tr>";
  for (const std::string& h : header) body_ += "<th>" + html_escape(h) + "</th>";
  body_ += "</tr></thead>\n<tbody>\n";
  for (const auto& row : rows) {
    body_ += "<tr>";
    for (const std::string& cell : row) body_ += "<td>" + html_escape(cell) + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</tbody>\n</table>\n";
}

void HtmlReport::figure(std::string_view svg, std::string_view caption) {
  const std::size_t at = svg.find("<svg");
  if (at == std::string_view::npos) throw input_error("figure: the text holds no <svg element");
  // The XML prolog and DOCTYPE before <svg are not allowed inside HTML: the element alone. Its
  // ids (gnuplot's patterns, filters, canvas) are prefixed per figure: one page is one id space.
  body_ += fmt::format("<figure class=\"plot\">\n{}\n<figcaption>{}</figcaption>\n</figure>\n",
                       prefixed_ids(svg.substr(at), fmt::format("f{}-", figures_ + 1)), html_escape(caption));
  ++figures_;
}

std::string HtmlReport::html() const {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{0}</title>\n"
      "<style>\n"
      "body {{ font-family: sans-serif; max-width: 1250px; margin: 2em auto; padding: 0 1em; color: #111; }}\n"
      "h1 {{ font-size: 1.6em; }} h2 {{ font-size: 1.25em; margin-top: 2em; border-bottom: 1px solid #ccc; }}\n"
      "table {{ border-collapse: collapse; margin: 0.8em 0; font-size: 0.92em; }}\n"
      "th, td {{ border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }}\n"
      "th {{ background: #f2f2f2; }}\n"
      "figure.plot {{ margin: 1em 0; }} figure.plot svg {{ max-width: 100%; height: auto; }}\n"
      "figcaption {{ font-size: 0.9em; color: #444; }}\n"
      "</style>\n</head>\n<body data-figures=\"{1}\">\n<h1>{0}</h1>\n{2}"
      "<script>\n"
      "// Marks how many figures the browser drew with a non-empty size (read by the browser test).\n"
      "(function () {{\n"
      "  var drawn = 0, svgs = document.querySelectorAll('figure.plot > svg');\n"
      "  for (var i = 0; i < svgs.length; i++) {{ var b = svgs[i].getBoundingClientRect();\n"
      "    if (b.width > 0 && b.height > 0 && svgs[i].getBBox().width > 0) drawn++; }}\n"
      "  document.body.setAttribute('data-figures-drawn', String(drawn));\n"
      "}})();\n"
      "</script>\n</body>\n</html>\n",
      html_escape(title_), figures_, body_);
}

}  // namespace sailcone::output
