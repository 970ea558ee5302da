// sailcone.trade: a trade study's design points (the runner of trade/trade_runner, every core
// or `threads`) kept in memory as columns, and its summary (the sailcone.trade.summary
// document), with the GIL released and Ctrl-C honoured between chunks.
#include <mutex>

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "sailcone/config/trade_config.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/jobs/trade_study.hpp"
#include "sailcone/output/trade_output.hpp"
#include "sailcone/trade/trade_runner.hpp"

namespace sailcone::python {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// What one point contributes to the columns (filled by the worker that computed it).
struct Row {
  trade::PointDigest digest;
  double inputs[10];
  double coefficients[5];
  std::string method;
  std::size_t equilibria = 0;
  bool filled = false;
};

}  // namespace

void bind_trade(py::module_& m) {
  m.def(
      "_trade",
      [](const py::object& config, std::optional<unsigned> threads) {
        const ConfigSource src = config_source(config);
        const config::TradeConfig tc = config::parse_trade(src.json, src.origin);
        if (threads && (*threads == 0 || *threads > 1024)) {
          throw sailcone::input_error(fmt::format("threads: must be an integer in [1, 1024], got '{}'", *threads));
        }
        const std::size_t n = trade::point_count(tc.spec);
        std::vector<Row> rows(n);
        trade::RunOptions ro;
        ro.threads = threads.value_or(0);
        std::optional<jobs::TradeSummaryParts> summary;
        {
          const py::gil_scoped_release release;
          // Each point's row is written by the worker that evaluated it (its own slot); the text
          // channel of the runner is not needed in memory.
          (void)trade::run_trade(
              tc.spec, ro,
              [&rows](const trade::DesignPointResult& r) {
                Row& row = rows[r.point.index];
                row.digest = trade::digest_of(r);
                const model::Design& d = r.point.design;
                const model::Sailcraft& s = d.sailcraft;
                const double in[10] = {d.orbit.altitude,    s.cm_offset,
                                       s.sail_area,         s.sail_mass,
                                       s.bus_mass,          s.drag_coefficient,
                                       s.specular_fraction, d.environment.density,
                                       r.point.spin_ratio,  r.point.target_beta.value_or(nan)};
                std::copy(std::begin(in), std::end(in), row.inputs);
                const model::Coefficients& k = r.coefficients;
                const double co[5] = {k.tau_am, k.tau_sm, k.tau_gm(), k.inertia_normal, k.inertia_transverse};
                std::copy(std::begin(co), std::end(co), row.coefficients);
                row.method = r.method;
                row.equilibria = r.equilibria.size();
                row.filled = true;
                return std::string();
              },
              [](std::size_t, std::size_t, const std::string&) {}, nullptr,
              [](std::size_t, std::size_t) {
                if (interrupted()) throw Interrupted{};
              });
          std::vector<trade::PointDigest> digests;
          digests.reserve(n);
          for (const Row& r : rows) digests.push_back(r.digest);
          summary = jobs::summarize_trade(tc, digests);
        }
        const auto count = static_cast<py::ssize_t>(n);
        py::dict cols;
        std::vector<std::int64_t> index(n);
        for (std::size_t i = 0; i < n; ++i) index[i] = static_cast<std::int64_t>(i);
        cols["index"] = owned_array(std::move(index), {count});
        const char* input_names[10] = {"altitude",   "cm_offset",        "sail_area",         "sail_mass",
                                       "bus_mass",   "drag_coefficient", "specular_fraction", "density",
                                       "spin_ratio", "target_beta"};
        for (int c = 0; c < 10; ++c) {
          std::vector<double> v(n);
          for (std::size_t i = 0; i < n; ++i) v[i] = rows[i].inputs[c];
          cols[input_names[c]] = owned_array(std::move(v), {count});
        }
        const char* coef_names[5] = {"tau_am", "tau_sm", "tau_gm", "inertia_normal", "inertia_transverse"};
        for (int c = 0; c < 5; ++c) {
          std::vector<double> v(n);
          for (std::size_t i = 0; i < n; ++i) v[i] = rows[i].coefficients[c];
          cols[coef_names[c]] = owned_array(std::move(v), {count});
        }
        auto num = [&](const char* name, auto field) {
          std::vector<double> v(n);
          for (std::size_t i = 0; i < n; ++i) v[i] = field(rows[i].digest);
          cols[name] = owned_array(std::move(v), {count});
        };
        num("best_km_per_day", [](const trade::PointDigest& d) { return d.best_km_per_day; });
        num("target_k_min", [](const trade::PointDigest& d) { return d.target_k_min; });
        num("target_km_per_day", [](const trade::PointDigest& d) { return d.target_km_per_day; });
        num("optimum_km_per_day", [](const trade::PointDigest& d) { return d.optimum_km_per_day; });
        std::vector<std::uint8_t> raises(n);
        std::vector<std::int64_t> eq(n);
        py::list stable_class, best_id, error, method;
        for (std::size_t i = 0; i < n; ++i) {
          raises[i] = rows[i].digest.target_raises;
          eq[i] = static_cast<std::int64_t>(rows[i].equilibria);
          stable_class.append(rows[i].digest.stable_class);
          best_id.append(rows[i].digest.best_id);
          error.append(rows[i].digest.error);
          method.append(rows[i].method);
        }
        cols["target_raises"] = owned_array(std::move(raises), {count}).attr("view")("bool");
        cols["equilibria"] = owned_array(std::move(eq), {count});
        cols["stable_class"] = stable_class;
        cols["best_id"] = best_id;
        cols["method"] = method;
        cols["error"] = error;
        py::dict d;
        d["columns"] = cols;
        d["summary"] = to_python(output::trade_summary_document(tc, summary->summary, summary->profile));
        return d;
      },
      py::arg("config"), py::arg("threads") = py::none());
}

}  // namespace sailcone::python
