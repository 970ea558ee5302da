#include "sailcone/output/html_report.hpp"
#include "sailcone/exceptions.hpp"

#include <cstdio>
#include <cstdlib>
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

void HtmlReport::verdict(std::string_view text) {
  verdict_ = std::string(text);
}

void HtmlReport::links(const std::vector<std::pair<std::string, std::string>>& items) {
  body_ += "<ul>\n";
  for (const auto& [text, href] : items)
    body_ += fmt::format("<li><a href=\"{}\">{}</a></li>\n", html_escape(href), html_escape(text));
  body_ += "</ul>\n";
}

std::string with_legible_text(std::string_view svg, double page_width_px, double min_px) {
  // The page draws an SVG at its column's width: text of size s in a viewBox w wide shows at
  // s * page / w pixels. Each font size below the floor is raised to it.
  double width = page_width_px;
  if (const std::size_t vb = svg.find("viewBox=\""); vb != std::string_view::npos) {
    double x0 = 0, y0 = 0, w = 0;
    if (std::sscanf(std::string(svg.substr(vb + 9, 64)).c_str(), "%lf %lf %lf", &x0, &y0, &w) == 3 && w > 0) width = w;
  }
  const double floor_size = min_px * width / page_width_px;
  std::string out;
  out.reserve(svg.size());
  static constexpr std::string_view key = "font-size=\"";
  std::size_t i = 0;
  for (;;) {
    const std::size_t at = svg.find(key, i);
    if (at == std::string_view::npos) break;
    const std::size_t v = at + key.size(), end = svg.find('"', v);
    if (end == std::string_view::npos) break;
    out.append(svg.substr(i, v - i));
    const std::string value(svg.substr(v, end - v));
    char* stop = nullptr;
    const double size = std::strtod(value.c_str(), &stop);
    if (stop != value.c_str() && *stop == '\0' && size < floor_size)
      out += fmt::format("{:.2f}", floor_size);
    else
      out += value;
    i = end;
  }
  out.append(svg.substr(i));
  return out;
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
  body_ += fmt::format(
      "<figure class=\"plot\">\n{}\n<figcaption>{}</figcaption>\n</figure>\n",
      with_legible_text(prefixed_ids(svg.substr(at), fmt::format("f{}-", figures_ + 1)), page_width_px, min_text_px),
      html_escape(caption));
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
      "p.verdict {{ font-size: 1.1em; padding: 0.6em 0.8em; border-left: 5px solid #0072B2; background: #f2f7fb; }}\n"
      "</style>\n</head>\n<body data-figures=\"{1}\">\n<h1>{0}</h1>\n{3}{2}"
      "<script>\n"
      "// Marks how many figures the browser drew with a non-empty size (read by the browser test).\n"
      "(function () {{\n"
      "  var drawn = 0, svgs = document.querySelectorAll('figure.plot > svg');\n"
      "  for (var i = 0; i < svgs.length; i++) {{ var b = svgs[i].getBoundingClientRect();\n"
      "    if (b.width > 0 && b.height > 0 && svgs[i].getBBox().width > 0) drawn++; }}\n"
      "  document.body.setAttribute('data-figures-drawn', String(drawn));\n"
      "  // Each figure's box on the page (x,y,w,h; CSS pixels): the test checks each is drawn, not blank.\n"
      "  var rects = [];\n"
      "  for (var j = 0; j < svgs.length; j++) {{ var r = svgs[j].getBoundingClientRect();\n"
      "    rects.push([r.left + window.scrollX, r.top + window.scrollY, r.width, r.height].map(Math.round).join(',')); }}\n"
      "  document.body.setAttribute('data-figure-rects', rects.join(';'));\n"
      "  document.body.setAttribute('data-page-height', String(document.documentElement.scrollHeight));\n"
      "}})();\n"
      "</script>\n</body>\n</html>\n",
      html_escape(title_), figures_, body_,
      verdict_.empty() ? std::string() : fmt::format("<p class=\"verdict\">{}</p>\n", html_escape(verdict_)));
}

}  // namespace sailcone::output
