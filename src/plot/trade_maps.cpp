#include "sailcone/plot/trade_maps.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/plot/contours.hpp"
#include "sailcone/plot/gnuplot.hpp"

namespace sailcone::plot {

namespace {

/// Half-widths of the cells around each sorted value (half the gap to the neighbours).
std::map<double, double> half_widths(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  std::map<double, double> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double l = i > 0 ? v[i] - v[i - 1] : (v.size() > 1 ? v[1] - v[0] : 1.0);
    const double r = i + 1 < v.size() ? v[i + 1] - v[i] : l;
    out[v[i]] = 0.5 * std::min(l, r);
  }
  return out;
}

constexpr int map_png_width = 1300;  ///< [px]
constexpr int map_png_height = 900;  ///< [px]

std::string map_terminals(const std::string& cmd, const std::filesystem::path& png, const std::filesystem::path& svg) {
  // The SVG at 0.8 of the PNG's size, as every other figure: drawn at the PNG's size, its text
  // (in points, like the PNG's) came out a quarter smaller than the PNG's.
  return png_and_svg_passes(cmd, png, svg, map_png_width, map_png_height, 1040, 720);
}

/// A map's plot area in fractions of the figure, fixed (set at screen): placed by each terminal's
/// font metrics, it moved between the PNG and the SVG.
struct PlotFrame {
  double left, right, bottom, top;  ///< [-] of the figure's width and height
  [[nodiscard]] std::string margins() const {
    return fmt::format(
        "set lmargin at screen {}\nset rmargin at screen {}\nset tmargin at screen {}\n"
        "set bmargin at screen {}\n",
        left, right, top, bottom);
  }
};
constexpr PlotFrame categorical_frame{0.09, 0.74, 0.1, 0.88};  ///< the key to the right
constexpr PlotFrame field_frame{0.09, 0.84, 0.2, 0.9};         ///< the colour bar right, the key below

std::string label_text(std::string_view id) {
  // Enhanced text would make '_' a subscript; the ids have none, but keep '+'/'-' readable.
  std::string out(id);
  return out;
}

}  // namespace

AxisStyle axis_style(trade::Axis a) {
  switch (a) {
    case trade::Axis::altitude:
      return {"altitude [km]", 1e-3};
    case trade::Axis::cm_offset:
      return {"c.m. offset r_c [m]", 1.0};
    case trade::Axis::sail_area:
      return {"sail area A_s [m^2]", 1.0};
    case trade::Axis::sail_mass:
      return {"sail mass [kg]", 1.0};
    case trade::Axis::bus_mass:
      return {"bus mass [kg]", 1.0};
    case trade::Axis::drag_coefficient:
      return {"C_D", 1.0};
    case trade::Axis::specular_fraction:
      return {"f_s", 1.0};
    case trade::Axis::spin_ratio:
      return {"ω_{no} / ω_o", 1.0};
    case trade::Axis::target_beta:
      return {"target cone angle β [deg]", 180.0 / constants::pi};
    case trade::Axis::eccentricity:
      return {"eccentricity e", 1.0};
    case trade::Axis::inclination:
      return {"inclination [deg]", 180.0 / constants::pi};
    case trade::Axis::ltan_hours:
      return {"local time of the ascending node [h]", 1.0};
    case trade::Axis::epoch:
      return {"epoch [Julian date, UTC]", 1.0};
    case trade::Axis::f107:
      return {"solar activity F10.7 = F10.7A [sfu]", 1.0};
    default:
      return {"atmosphere", 1.0};
  }
}

namespace {

/// A map's cells on their rectilinear grid, in plotted units.
struct MapGrid {
  std::vector<double> x, y;         ///< ascending, unique
  std::map<double, double> hx, hy;  ///< half widths of the cells
  /// One pixel of the PNG in plotted units: how far each box reaches over its neighbours.
  /// Boxes that only meet leave a light seam where both edges are anti-aliased; overlapping by a
  /// pixel, the box drawn later covers the fringe of the one before (and moves the edge by at
  /// most a pixel).
  double pad_x = 0.0, pad_y = 0.0;
  [[nodiscard]] double x_lo() const { return x.front() - hx.at(x.front()); }
  [[nodiscard]] double x_hi() const { return x.back() + hx.at(x.back()); }
  [[nodiscard]] double y_lo() const { return y.front() - hy.at(y.front()); }
  [[nodiscard]] double y_hi() const { return y.back() + hy.at(y.back()); }
};

MapGrid map_grid(const std::vector<trade::MapCell>& cells, const AxisStyle& xs, const AxisStyle& ys,
                 const PlotFrame& frame) {
  MapGrid g;
  for (const auto& c : cells) {
    g.x.push_back(c.x * xs.scale);
    g.y.push_back(c.y * ys.scale);
  }
  g.hx = half_widths(g.x);
  g.hy = half_widths(g.y);
  for (auto* v : {&g.x, &g.y}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  if (!g.x.empty()) {
    g.pad_x = (g.x_hi() - g.x_lo()) / ((frame.right - frame.left) * map_png_width);
    g.pad_y = (g.y_hi() - g.y_lo()) / ((frame.top - frame.bottom) * map_png_height);
  }
  return g;
}

/// Each cell's kind on the grid (x index major), -1 where no cell is.
struct KindGrid {
  std::size_t nx = 0, ny = 0;
  std::vector<int> kind;
  [[nodiscard]] int at(std::size_t i, std::size_t j) const { return kind[i * ny + j]; }
};

KindGrid kind_grid(const MapGrid& g) {
  return {g.x.size(), g.y.size(), std::vector<int>(g.x.size() * g.y.size(), -1)};
}

void set_kind(KindGrid& kinds, const MapGrid& g, double px, double py, int k) {
  const auto index = [](const std::vector<double>& axis, double v) {
    return static_cast<std::size_t>(std::lower_bound(axis.begin(), axis.end(), v) - axis.begin());
  };
  kinds.kind[index(g.x, px) * kinds.ny + index(g.y, py)] = k;
}

/// The boxes of the cells of kind k, merged along x into runs of neighbouring cells: one box per
/// run, from the first cell's left edge to the last one's right edge. Drawn cell by cell, the 6,800
/// missing cells of a 100 x 100 map took pngcairo 0.08 s for their pattern fill alone, more than
/// the rest of the figure; a run is the same area in a single box and leaves no seams inside it.
std::string run_boxes(const MapGrid& g, const KindGrid& kinds, int k) {
  std::string out;
  for (std::size_t j = 0; j < kinds.ny; ++j) {
    for (std::size_t i = 0; i < kinds.nx;) {
      if (kinds.at(i, j) != k) {
        ++i;
        continue;
      }
      std::size_t e = i;
      while (e + 1 < kinds.nx && kinds.at(e + 1, j) == k) ++e;
      const double hy = g.hy.at(g.y[j]) + g.pad_y;
      if (i == e) {
        out += fmt::format("{} {} {} {}\n", g.x[i], g.y[j], g.hx.at(g.x[i]) + g.pad_x, hy);
      } else {
        const double lo = g.x[i] - g.hx.at(g.x[i]) - g.pad_x;
        const double hi = g.x[e] + g.hx.at(g.x[e]) + g.pad_x;
        out += fmt::format("{} {} {} {}\n", 0.5 * (lo + hi), g.y[j], 0.5 * (hi - lo), hy);
      }
      i = e + 1;
    }
  }
  return out;
}

/// Whether at least two values are evenly spaced, to 1e-6 of their step.
bool evenly_spaced(const std::vector<double>& v) {
  if (v.size() < 2) return false;
  const double step = (v.back() - v.front()) / static_cast<double>(v.size() - 1);
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (!(std::abs(v[i] - v[i - 1] - step) <= 1e-6 * step)) return false;
  }
  return step > 0.0;
}

/// The axes span exactly the swept cells (autoscale would pad 500-1000 km out to 400-1100).
std::string trimmed_ranges(const MapGrid& g) {
  return fmt::format("set xrange [{}:{}]\nset yrange [{}:{}]\nset autoscale noextend\n", g.x_lo(), g.x_hi(), g.y_lo(),
                     g.y_hi());
}

}  // namespace

namespace {

/// A colour blended toward white: the lowering cells of a class, lighter than its raising ones.
std::string lighter(std::string_view hex, double toward_white) {
  const auto channel = [&](int i) {
    const int v = std::stoi(std::string(hex.substr(1 + 2 * i, 2)), nullptr, 16);
    return static_cast<int>(std::lround(v + toward_white * (255 - v)));
  };
  return fmt::format("#{:02X}{:02X}{:02X}", channel(0), channel(1), channel(2));
}

/// One category of a categorical map: its key entry and colour, and its cells.
struct Category {
  std::string title;
  std::string colour;
  std::string rows;
};

/// Cells coloured by category, one key entry each, in the given order; the key in a fixed place
/// (right of the plot) and fixed margins, so that the PNG and the SVG lay it out alike.
std::string categorical_map(const std::vector<Category>& categories, const MapGrid& g, bool any_cell,
                            const AxisStyle& xs, const AxisStyle& ys, const std::string& title,
                            const std::string& key_title, const std::filesystem::path& png,
                            const std::filesystem::path& svg) {
  std::ostringstream s;
  s << embedded_plot_style();
  s << fmt::format("set key at screen 0.76,screen 0.88 left top vertical Left reverse box font ',10' title '{}'\n",
                   key_title);
  s << categorical_frame.margins();
  s << fmt::format("set xlabel \"{}\" font ',12'\nset ylabel \"{}\" font ',12'\n", xs.title, ys.title);
  s << fmt::format("set title \"{}\" font ',12'\n", title);
  if (any_cell) s << trimmed_ranges(g) << "unset grid\n";
  std::string cmd = "plot ";
  std::size_t i = 0;
  for (const Category& c : categories) {
    if (c.rows.empty()) continue;
    s << fmt::format("$b{} << EOD\n{}EOD\n", i, c.rows);
    cmd += fmt::format("{}$b{} using 1:2:3:4 with boxxyerror fs solid 1.0 noborder lc rgb '{}' title '{}'",
                       i ? ", \\\n     " : "", i, c.colour, label_text(c.title));
    ++i;
  }
  if (i == 0) cmd += "NaN notitle";
  cmd += "\n";
  s << map_terminals(cmd, png, svg);
  return s.str();
}

}  // namespace

std::string class_map_script(const std::vector<trade::MapCell>& cells, trade::Axis x, trade::Axis y,
                             const std::filesystem::path& png, const std::filesystem::path& svg) {
  const AxisStyle xs = axis_style(x), ys = axis_style(y);
  const MapGrid g = cells.empty() ? MapGrid{} : map_grid(cells, xs, ys, categorical_frame);
  // Each stable class twice: where its best equilibrium raises the orbit (the class's colour)
  // and where it lowers it (the same colour, lighter); gray for none, black for an error.
  std::map<std::string, std::pair<bool, bool>> by_class;  // class -> any cell raising, lowering
  KindGrid kinds = kind_grid(g);
  std::vector<std::pair<std::string, bool>> keys;  // the kind of each cell: (class, raises)
  std::vector<int> kind_of_cell;
  for (const auto& c : cells) {
    const bool raises = std::isfinite(c.km_per_day) && c.km_per_day > 0.0;
    auto& any = by_class[c.stable_class];
    (raises ? any.first : any.second) = true;
    const auto key = std::make_pair(c.stable_class, raises);
    const auto it = std::find(keys.begin(), keys.end(), key);
    kind_of_cell.push_back(static_cast<int>(it - keys.begin()));
    if (it == keys.end()) keys.push_back(key);
  }
  for (std::size_t n = 0; n < cells.size(); ++n)
    set_kind(kinds, g, cells[n].x * xs.scale, cells[n].y * ys.scale, kind_of_cell[n]);
  const auto rows_of = [&](const std::string& cls, bool raises) {
    const auto it = std::find(keys.begin(), keys.end(), std::make_pair(cls, raises));
    return it == keys.end() ? std::string() : run_boxes(g, kinds, static_cast<int>(it - keys.begin()));
  };
  // Okabe-Ito for the classes (categorical).
  const std::array<std::string_view, 7> colors{okabe_ito::blue,   okabe_ito::vermillion,     okabe_ito::bluish_green,
                                               okabe_ito::orange, okabe_ito::reddish_purple, okabe_ito::sky_blue,
                                               okabe_ito::yellow};
  std::vector<Category> cats;
  std::size_t coloured = 0;
  for (const auto& [cls, any] : by_class) {
    if (cls == "none" || cls == "error") {
      const std::string what = cls == "none" ? "none: no stable equilibrium" : "error: not evaluated";
      cats.push_back({what, cls == "none" ? std::string("#dddddd") : std::string(okabe_ito::black),
                      rows_of(cls, true) + rows_of(cls, false)});
      continue;
    }
    const std::string_view colour = colors[coloured++ % colors.size()];
    cats.push_back({cls + " raises", std::string(colour), rows_of(cls, true)});
    cats.push_back({cls + " lowers", lighter(colour, 0.6), rows_of(cls, false)});
  }
  return categorical_map(cats, g, !cells.empty(), xs, ys,
                         "Stability regions: best stable orbit-raising equilibrium without control, else the first "
                         "stable one (closed form)",
                         "stable class", png, svg);
}

std::string season_stable_map_script(const std::vector<trade::MapCell>& cells, trade::Axis x, trade::Axis y,
                                     const std::filesystem::path& png, const std::filesystem::path& svg) {
  const AxisStyle xs = axis_style(x), ys = axis_style(y);
  const MapGrid g = cells.empty() ? MapGrid{} : map_grid(cells, xs, ys, categorical_frame);
  std::vector<Category> cats{{"stable at its worst date", std::string(okabe_ito::blue), {}},
                             {"unstable at its worst date", std::string(okabe_ito::vermillion), {}},
                             {"not found at its worst date", "#dddddd", {}}};
  KindGrid kinds = kind_grid(g);
  for (const auto& c : cells) {
    if (c.has_season) set_kind(kinds, g, c.x * xs.scale, c.y * ys.scale, !c.season_found ? 2 : c.season_stable ? 0 : 1);
  }
  for (std::size_t k = 0; k < cats.size(); ++k) cats[k].rows = run_boxes(g, kinds, static_cast<int>(k));
  return categorical_map(cats, g, !cells.empty(), xs, ys,
                         "The target's periodic response at each design's worst date of the season (Floquet)",
                         "worst date", png, svg);
}

std::string field_map_script(const std::vector<trade::MapCell>& cells, trade::Axis x, trade::Axis y, MapField field,
                             const std::filesystem::path& png, const std::filesystem::path& svg) {
  const AxisStyle xs = axis_style(x), ys = axis_style(y);
  auto value = [&](const trade::MapCell& c) {
    switch (field) {
      case MapField::k_min:
        return c.k_min;
      case MapField::km_per_day:
        return c.km_per_day;
      case MapField::season_km_per_day:
        return c.has_season && c.season_found ? c.season_km_per_day : std::nan("");
      default:
        return c.target_km_per_day;
    }
  };
  // k_min spans decades (and is 0 where the target needs no control): a log colour scale,
  // with the zero cells drawn apart. The raising rates are linear, with their zero contour.
  const bool log_scale = field == MapField::k_min;
  std::ostringstream s;
  s << embedded_plot_style();
  s << fmt::format("set xlabel \"{}\" font ',12'\nset ylabel \"{}\" font ',12'\n", xs.title, ys.title);
  const char* title = field == MapField::k_min
                          ? "Minimum stabilizing gain k_{min} of the target (closed form, log scale)"
                      : field == MapField::km_per_day ? "Best stable orbit-raising rate without control (closed form)"
                      : field == MapField::season_km_per_day
                          ? "Orbit-raising rate of the target at each design's worst date of the season"
                          : "Orbit-raising rate of the target (negative: lowers)";
  // What a cell without a value means, for the key.
  const char* missing_title = field == MapField::k_min        ? "no value: the target is no equilibrium here"
                              : field == MapField::km_per_day ? "no value: no stable equilibrium raises the orbit"
                              : field == MapField::season_km_per_day ? "no value: no response found at the worst date"
                                                                     : "no value: the target is no equilibrium here";
  s << fmt::format("set title \"{}\" font ',12'\n", title);
  s << fmt::format("set cblabel \"{}\" font ',11'\n", log_scale ? "k_{min} [N m/rad]" : "rate [km/day]");
  s << field_frame.margins();
  if (cells.empty()) {
    s << map_terminals(
        "set label 'no value anywhere on this slice' at graph 0.5, graph 0.5 center\nunset colorbox\nplot NaN notitle\n",
        png, svg);
    return s.str();
  }
  const MapGrid g = map_grid(cells, xs, ys, field_frame);
  std::map<std::pair<double, double>, double> at;
  for (const auto& c : cells) at[{c.x * xs.scale, c.y * ys.scale}] = value(c);
  // On an even grid (a sweep's) the coloured cells are an image, one pixel a cell: pngcairo draws
  // it in a fraction of the time 10^4 boxes take, and the SVG holds it as one embedded PNG (57 kB
  // where the boxes made 1 MB). Cells without a colour are NaN pixels, which gnuplot leaves
  // undrawn. An uneven grid keeps a box per cell.
  const bool as_image = evenly_spaced(g.x) && evenly_spaced(g.y);
  std::ostringstream shown;
  std::vector<std::vector<std::string>> pixel(g.y.size(), std::vector<std::string>(g.x.size(), "NaN"));
  KindGrid kinds = kind_grid(g);  // 0 shown, 1 zero (k_min), 2 missing
  constexpr int zero_kind = 1, missing_kind = 2;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::vector<std::vector<double>> z(g.x.size(), std::vector<double>(g.y.size(), std::nan("")));
  for (std::size_t i = 0; i < g.x.size(); ++i) {
    for (std::size_t j = 0; j < g.y.size(); ++j) {
      const auto it = at.find({g.x[i], g.y[j]});
      const double v = it == at.end() ? std::nan("") : it->second;
      int& kind = kinds.kind[i * kinds.ny + j];
      if (!std::isfinite(v)) {
        kind = missing_kind;
      } else if (log_scale && v <= 0.0) {
        kind = zero_kind;
      } else {
        kind = 0;
        std::ostringstream value;
        value << v;
        if (as_image) {
          pixel[j][i] = value.str();
        } else {
          shown << fmt::format("{} {} {} {} ", g.x[i], g.y[j], g.hx.at(g.x[i]) + g.pad_x, g.hy.at(g.y[j]) + g.pad_y)
                << value.str() << "\n";
        }
        lo = std::min(lo, v), hi = std::max(hi, v);
        z[i][j] = log_scale ? std::log10(v) : v;
      }
    }
  }
  const auto block = [&](const char* name, const std::string& r) {
    s << '$' << name << " << EOD\n" << (r.empty() ? "NaN NaN NaN NaN NaN\n" : r) << "EOD\n";
    return !r.empty();
  };
  const bool any = lo <= hi;
  if (as_image && any) {
    // Rows of constant y, x fastest, as gnuplot's image reads a grid.
    for (std::size_t j = 0; j < g.y.size(); ++j) {
      for (std::size_t i = 0; i < g.x.size(); ++i) shown << fmt::format("{} {} {}\n", g.x[i], g.y[j], pixel[j][i]);
      shown << '\n';
    }
  }
  block("cells", shown.str());
  const bool any_zero = block("zero", run_boxes(g, kinds, zero_kind));
  const bool any_missing = block("missing", run_boxes(g, kinds, missing_kind));
  const bool single = any && !(hi > lo);
  if (log_scale || !any) {
    s << viridis_palette();
  } else {
    // A rate is read by its sign first: a diverging map, white at 0, vermillion where the orbit
    // is lowered and blue where it is raised, each side scaled to its own extreme (viridis from
    // -40 to +3 gave every raising value the same yellow).
    const double neg = std::min(lo, 0.0), pos = std::max(hi, 0.0);
    std::string stops;
    if (neg < 0.0) stops += fmt::format("{} '#B2182B', {} '#EF8A62', ", neg, 0.5 * neg);
    stops += "0 '#F7F7F7'";
    if (pos > 0.0) stops += fmt::format(", {} '#67A9CF', {} '#2166AC'", 0.5 * pos, pos);
    s << fmt::format("set palette defined ({})\n", stops);
  }
  s << trimmed_ranges(g) << "unset grid\n"
    << "set key at screen 0.5,screen 0.015 center bottom horizontal maxrows 2 box lw 0.5 font ',10'\n";
  s << "set style textbox opaque noborder margins 1,1\n";
  if (any) {
    // One value only (say a single design): the bar spans a little around it and says so,
    // instead of running from the value to the value plus one.
    if (log_scale) {
      s << fmt::format("set logscale cb\nset cbrange [{}:{}]\nset format cb '10^{{%T}}'\n", single ? lo / 2.0 : lo,
                       single ? lo * 2.0 : hi);
    } else if (single) {
      const double d = std::max(0.05 * std::abs(lo), 1e-3);
      s << fmt::format("set cbrange [{}:{}]\n", std::min(lo - d, lo < 0.0 ? lo - d : -d),
                       std::max(lo + d, lo > 0.0 ? lo + d : d));
    } else {
      s << fmt::format("set cbrange [{}:{}]\n", std::min(lo, 0.0), std::max(hi, 0.0));
    }
    if (single)
      s << fmt::format("set label 99 \"every cell: {:.4g}\" at graph 0.98, graph 0.04 right front boxed font ',10'\n",
                       lo);
  }
  // Contours computed here on the cell centres (none through a cell with a missing corner),
  // one label per level, on a white box so that the line stays readable.
  std::vector<double> levels = log_scale ? decade_levels(lo, hi, 8) : linear_levels(lo, hi, 8);
  // One number format for every contour label: the decimals of the finest level step.
  int decimals = 0;
  for (const double level : levels) {
    while (decimals < 6 && std::abs(level * std::pow(10.0, decimals) - std::round(level * std::pow(10.0, decimals))) >
                               1e-9 * std::max(1.0, std::abs(level * std::pow(10.0, decimals))))
      ++decimals;
  }
  const auto level_text = [&](double level) {
    return log_scale ? fmt::format("{:.0e}", level) : fmt::format("{:.{}f}", level == 0.0 ? 0.0 : level, decimals);
  };
  std::ostringstream lines, zero_line;
  int label_no = 0;
  for (const double level : levels) {
    const auto seg = contour_segments(g.x, g.y, z, log_scale ? std::log10(level) : level);
    if (seg.empty()) continue;
    const bool zero = !log_scale && level == 0.0;
    for (const auto& q : seg) (zero ? zero_line : lines) << fmt::format("{} {}\n{} {}\n\n", q.x0, q.y0, q.x1, q.y1);
    // Labels staggered along their lines, so that neighbouring levels do not share one row.
    const auto& mid = seg[std::min(seg.size() - 1, seg.size() * static_cast<std::size_t>(1 + label_no % 3) / 4)];
    s << fmt::format("set label {} \"{}\" at {},{} center front boxed font ',9' tc rgb '#000000'\n", 100 + label_no++,
                     level_text(level), 0.5 * (mid.x0 + mid.x1), 0.5 * (mid.y0 + mid.y1));
  }
  const std::string line_rows = lines.str(), zero_rows = zero_line.str();
  s << "$contours << EOD\n" << (line_rows.empty() ? "NaN NaN\n" : line_rows) << "EOD\n";
  s << "$zero_contour << EOD\n" << (zero_rows.empty() ? "NaN NaN\n" : zero_rows) << "EOD\n";
  std::string cmd;
  if (!any && !any_zero)
    cmd += "set label 'no value anywhere on this slice' at graph 0.5, graph 0.5 center\nunset colorbox\n";
  cmd += as_image && any ? "plot $cells using 1:2:3 with image notitle"
                         : "plot $cells using 1:2:3:4:5 with boxxyerror fs solid 1.0 noborder lc palette notitle";
  if (any_zero) {
    cmd += fmt::format(
        ", \\\n     $zero using 1:2:3:4 with boxxyerror fs solid 1.0 noborder lc rgb '{}' title "
        "'k_{{min}} = 0: stable without control'",
        "#f4e9c9");
  }
  if (any_missing) {
    cmd += fmt::format(
        ", \\\n     $missing using 1:2:3:4 with boxxyerror fs pattern 4 transparent noborder lc rgb '#b0b0b0' "
        "title '{}'",
        missing_title);
  }
  if (!line_rows.empty()) cmd += ", \\\n     $contours using 1:2 with lines lw 1 lc rgb '#000000' notitle";
  if (!zero_rows.empty()) {
    cmd +=
        ", \\\n     $zero_contour using 1:2 with lines lw 2.5 dt 2 lc rgb '#000000' title '0 km/day: where raising turns to lowering'";
  }
  cmd += "\n";
  s << map_terminals(cmd, png, svg);
  return s.str();
}

std::string torque_profile_script(const trade::TorqueProfile& p, const std::filesystem::path& png,
                                  const std::filesystem::path& svg) {
  std::ostringstream s;
  s << embedded_plot_style();
  s << "set logscale y\nset format y '10^{%L}'\nset key outside right top vertical box font ',10'\n";
  s << "set xlabel \"altitude [km]\" font ',12'\nset ylabel \"moment coefficient [N m]\" font ',12'\n";
  s << fmt::format("set title \"Environmental moment coefficients ({})\" font ',12'\n",
                   p.density_from_model ? "density from the atmosphere model" : "explicit density held fixed");
  s << "$t << EOD\n";
  for (const auto& x : p.samples)
    s << fmt::format("{} {} {} {}\n", x.altitude * 1e-3, x.tau_am, x.tau_sm, x.three_tau_gm);
  s << "EOD\n";
  for (std::size_t i = 0; i < p.crossovers.size(); ++i) {
    const auto& c = p.crossovers[i];
    s << fmt::format("set arrow {} from {}, graph 0 to {}, graph 1 nohead dt 2 lc rgb '#555555'\n", i + 1,
                     c.altitude * 1e-3, c.altitude * 1e-3);
    std::string pair = c.pair;
    std::replace(pair.begin(), pair.end(), '_', ' ');
    s << fmt::format("set label {} \"{} {:.0f} km\" at {}, graph {} rotate by 90 font ',9' offset 1,0\n", i + 1, pair,
                     c.altitude * 1e-3, c.altitude * 1e-3, 0.05);
  }
  const std::string cmd =
      "plot $t using 1:2 with lines lw 2.2 lc rgb '#D55E00' title 'τ_{am} aerodynamic (Eq. 17)', \\\n"
      "     $t using 1:3 with lines lw 2.2 dt 2 lc rgb '#E69F00' title 'τ_{sm} solar (Eq. 19)', \\\n"
      "     $t using 1:4 with lines lw 2.2 dt 4 lc rgb '#009E73' title '3|τ_{gm}| gravity gradient (Eq. 24)'\n";
  s << map_terminals(cmd, png, svg);
  return s.str();
}

std::vector<std::string> write_trade_plots(const config::TradeConfig& tc, const trade::TradeSummary& s,
                                           const trade::TorqueProfile& p, const std::filesystem::path& dir) {
  std::vector<Figure> jobs;
  if (tc.map_axes && s.map && !s.map->cells.empty()) {
    // Plain names, not a structured binding: clang 14 cannot capture those.
    const trade::Axis x = tc.map_axes->first;
    const trade::Axis y = tc.map_axes->second;
    jobs.push_back(Figure{"stability_map", [&, x, y](const auto& a, const auto& b) {
                            return class_map_script(s.map->cells, x, y, a, b);
                          }});
    jobs.push_back(Figure{"km_per_day_map", [&, x, y](const auto& a, const auto& b) {
                            return field_map_script(s.map->cells, x, y, MapField::km_per_day, a, b);
                          }});
    if (tc.spec.target_type) {
      jobs.push_back(Figure{"k_min_map", [&, x, y](const auto& a, const auto& b) {
                              return field_map_script(s.map->cells, x, y, MapField::k_min, a, b);
                            }});
      jobs.push_back(Figure{"target_km_per_day_map", [&, x, y](const auto& a, const auto& b) {
                              return field_map_script(s.map->cells, x, y, MapField::target_km_per_day, a, b);
                            }});
    }
    if (tc.spec.season) {
      // Off the paper's geometry the maps above are the sun-on-normal figures; these are the
      // season's, at each design's worst date.
      jobs.push_back(Figure{"season_stable_map", [&, x, y](const auto& a, const auto& b) {
                              return season_stable_map_script(s.map->cells, x, y, a, b);
                            }});
      jobs.push_back(Figure{"season_raise_rate_map", [&, x, y](const auto& a, const auto& b) {
                              return field_map_script(s.map->cells, x, y, MapField::season_km_per_day, a, b);
                            }});
    }
  }
  if (p.samples.size() >= 2) {
    jobs.push_back(
        Figure{"torque_ratios", [&](const auto& a, const auto& b) { return torque_profile_script(p, a, b); }});
  }
  run_gnuplot_figures(jobs, dir);
  std::vector<std::string> names;
  for (const Figure& f : jobs) names.push_back(f.name);
  return names;
}

}  // namespace sailcone::plot
