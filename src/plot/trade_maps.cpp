#include "sailcone/plot/trade_maps.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "sailcone/constants.hpp"
#include "sailcone/plot/bifurcation_plot.hpp"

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

std::string map_terminals(const std::string& cmd, const std::filesystem::path& png, const std::filesystem::path& svg) {
  return png_and_svg_passes(cmd, png, svg, 1300, 900, 1300, 900);
}

std::string label_text(std::string_view id) {
  // Enhanced text would make '_' a subscript; the ids have none, but keep '+'/'-' readable.
  std::string out(id);
  return out;
}

}  // namespace

AxisStyle axis_style(trade::Axis a) {
  switch (a) {
    case trade::Axis::altitude: return {"altitude [km]", 1e-3};
    case trade::Axis::cm_offset: return {"c.m. offset r_c [m]", 1.0};
    case trade::Axis::sail_area: return {"sail area A_s [m^2]", 1.0};
    case trade::Axis::sail_mass: return {"sail mass [kg]", 1.0};
    case trade::Axis::bus_mass: return {"bus mass [kg]", 1.0};
    case trade::Axis::drag_coefficient: return {"C_D", 1.0};
    case trade::Axis::specular_fraction: return {"f_s", 1.0};
    case trade::Axis::spin_ratio: return {"ω_{no} / ω_o", 1.0};
    case trade::Axis::target_beta: return {"target cone angle β [deg]", 180.0 / constants::pi};
    default: return {"atmosphere", 1.0};
  }
}

std::string class_map_script(const std::vector<output::MapCell>& cells, trade::Axis x, trade::Axis y,
                             const std::filesystem::path& png, const std::filesystem::path& svg) {
  const AxisStyle xs = axis_style(x), ys = axis_style(y);
  std::vector<double> xv, yv;
  for (const auto& c : cells) {
    xv.push_back(c.x * xs.scale);
    yv.push_back(c.y * ys.scale);
  }
  const auto hx = half_widths(xv), hy = half_widths(yv);
  std::map<std::string, std::string> blocks;
  for (const auto& c : cells) {
    const double px = c.x * xs.scale, py = c.y * ys.scale;
    blocks[c.stable_class] += fmt::format("{} {} {} {}\n", px, py, hx.at(px), hy.at(py));
  }
  const std::array<const char*, 12> colors{"#1f5fa8", "#b22222", "#2e8b57", "#ff7f00", "#6a3d9a", "#17becf",
                                           "#8b4513", "#bcbd22", "#e377c2", "#7f7f7f", "#000000", "#aec7e8"};
  std::ostringstream s;
  s << embedded_plot_style();
  s << "set key outside right top vertical box font ',10' title 'stable class'\n";
  s << fmt::format("set xlabel \"{}\" font ',12'\nset ylabel \"{}\" font ',12'\n", xs.title, ys.title);
  s << "set title \"Stability regions: best stable orbit-raising equilibrium without control, else the first stable "
       "one (closed form)\" font ',12'\n";
  std::string cmd = "plot ";
  std::size_t i = 0;
  for (const auto& [cls, data] : blocks) {
    s << fmt::format("$b{} << EOD\n{}EOD\n", i, data);
    const char* color = cls == "none" ? "#dddddd" : (cls == "error" ? "#ff00ff" : colors[i % colors.size()]);
    cmd += fmt::format("{}$b{} using 1:2:3:4 with boxxyerror fs solid 1.0 noborder lc rgb '{}' title '{}'",
                       i ? ", \\\n     " : "", i, color, label_text(cls));
    ++i;
  }
  cmd += "\n";
  s << map_terminals(cmd, png, svg);
  return s.str();
}

std::string field_map_script(const std::vector<output::MapCell>& cells, trade::Axis x, trade::Axis y, MapField field,
                             const std::filesystem::path& png, const std::filesystem::path& svg) {
  const AxisStyle xs = axis_style(x), ys = axis_style(y);
  auto value = [&](const output::MapCell& c) {
    switch (field) {
      case MapField::k_min: return c.k_min;
      case MapField::km_per_day: return c.km_per_day;
      default: return c.target_km_per_day;
    }
  };
  // Grid order for splot: x blocks separated by blank lines, y ascending within a block.
  std::vector<output::MapCell> sorted = cells;
  std::sort(sorted.begin(), sorted.end(), [](const output::MapCell& a, const output::MapCell& b) {
    return a.x != b.x ? a.x < b.x : a.y < b.y;
  });
  std::ostringstream data;
  bool any = false;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (i > 0 && sorted[i].x != sorted[i - 1].x) data << "\n";
    const double v = value(sorted[i]);
    any = any || std::isfinite(v);
    data << fmt::format("{} {} {}\n", sorted[i].x * xs.scale, sorted[i].y * ys.scale, std::isfinite(v) ? fmt::format("{}", v) : "NaN");
  }
  std::ostringstream s;
  s << embedded_plot_style();
  s << "set datafile missing 'NaN'\nset view map\nset pm3d at b\nunset surface\n";
  s << "set contour base\nset cntrparam levels auto 8\nset cntrlabel onecolor\nunset key\n";
  s << "set palette rgbformulae 33,13,10\n";
  s << fmt::format("set xlabel \"{}\" font ',12'\nset ylabel \"{}\" font ',12'\n", xs.title, ys.title);
  const char* title = field == MapField::k_min ? "Minimum stabilizing gain k_{min} of the target [N m/rad] (closed form)"
                      : field == MapField::km_per_day
                          ? "Best stable orbit-raising rate without control [km/day] (blank: none)"
                          : "Orbit-raising rate of the target [km/day] (negative: lowers)";
  s << fmt::format("set title \"{}\" font ',12'\n", title);
  // The whole swept range, also where the value is missing (autoscale would drop those cells).
  if (!sorted.empty()) {
    double ylo = sorted.front().y, yhi = sorted.front().y;
    for (const auto& c : sorted) {
      ylo = std::min(ylo, c.y);
      yhi = std::max(yhi, c.y);
    }
    if (sorted.back().x > sorted.front().x) {
      s << fmt::format("set xrange [{}:{}]\n", sorted.front().x * xs.scale, sorted.back().x * xs.scale);
    }
    if (yhi > ylo) s << fmt::format("set yrange [{}:{}]\n", ylo * ys.scale, yhi * ys.scale);
  }
  s << "$grid << EOD\n" << data.str() << "EOD\n";
  const std::string cmd = any ? "splot $grid using 1:2:3 with pm3d notitle, $grid using 1:2:3 with lines lw 1.2 lc rgb "
                                "'black' notitle\n"
                              : "set label 'no value anywhere on this slice' at graph 0.3, graph 0.5\n"
                                "plot $grid using 1:2 with points pt 0 notitle\n";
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
  for (const auto& x : p.samples) s << fmt::format("{} {} {} {}\n", x.altitude * 1e-3, x.tau_am, x.tau_sm, x.three_tau_gm);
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
      "plot $t using 1:2 with lines lw 2.2 lc rgb '#1f5fa8' title 'τ_{am} aerodynamic (Eq. 17)', \\\n"
      "     $t using 1:3 with lines lw 2.2 lc rgb '#ff7f00' title 'τ_{sm} solar (Eq. 19)', \\\n"
      "     $t using 1:4 with lines lw 2.2 lc rgb '#2e8b57' title '3|τ_{gm}| gravity gradient (Eq. 24)'\n";
  s << map_terminals(cmd, png, svg);
  return s.str();
}

std::vector<std::string> write_trade_plots(const config::TradeConfig& tc, const output::TradeSummary& s,
                                           const trade::TorqueProfile& p, const std::filesystem::path& dir) {
  using Script = std::function<std::string(const std::filesystem::path&, const std::filesystem::path&)>;
  std::vector<std::pair<std::string, Script>> jobs;
  if (tc.map_axes && !s.map.empty()) {
    // Plain names, not a structured binding: clang 14 cannot capture those.
    const trade::Axis x = tc.map_axes->first;
    const trade::Axis y = tc.map_axes->second;
    jobs.emplace_back("stability_map", [&, x, y](const auto& a, const auto& b) { return class_map_script(s.map, x, y, a, b); });
    jobs.emplace_back("km_per_day_map",
                      [&, x, y](const auto& a, const auto& b) { return field_map_script(s.map, x, y, MapField::km_per_day, a, b); });
    if (tc.spec.target_type) {
      jobs.emplace_back("k_min_map",
                        [&, x, y](const auto& a, const auto& b) { return field_map_script(s.map, x, y, MapField::k_min, a, b); });
      jobs.emplace_back("target_km_per_day_map", [&, x, y](const auto& a, const auto& b) {
        return field_map_script(s.map, x, y, MapField::target_km_per_day, a, b);
      });
    }
  }
  if (p.samples.size() >= 2) {
    jobs.emplace_back("torque_ratios", [&](const auto& a, const auto& b) { return torque_profile_script(p, a, b); });
  }
  // One gnuplot per figure, side by side: each writes its own temporary files.
  std::vector<std::exception_ptr> errors(jobs.size());
  std::vector<std::thread> pool;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    pool.emplace_back([&, i] {
      try {
        run_gnuplot_two_outputs(jobs[i].second, dir / (jobs[i].first + ".png"), dir / (jobs[i].first + ".svg"));
      } catch (...) {
        errors[i] = std::current_exception();
      }
    });
  }
  for (auto& t : pool) t.join();
  std::vector<std::string> names;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (errors[i]) std::rethrow_exception(errors[i]);
    names.push_back(jobs[i].first);
  }
  return names;
}

}  // namespace sailcone::plot
