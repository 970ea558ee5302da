// sailcone.simulate and sailcone.monte_carlo: the attitude simulation (Eq. 1 with the torques
// of Eqs. 17, 19, 21 and the controls 65, 66, 70) as numpy arrays, and Monte Carlo over seeded
// draws with the GIL released and Ctrl-C honoured between runs.
#include <thread>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "sailcone/api/simulation_run.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/output/simulation_output.hpp"
#include "sailcone/sim/metrics.hpp"

namespace sailcone::python {

void bind_simulation(py::module_& m) {
  m.def(
      "_simulate",
      [](const py::object& config) {
        const config::SimulationSpec spec = simulation_spec(config);
        SimulationResult r;
        {
          const py::gil_scoped_release release;
          r = simulate(spec);
        }
        const auto& s = r.trajectory.samples;
        const auto n = static_cast<py::ssize_t>(s.size());
        std::vector<double> t(s.size()), to(s.size()), beta(s.size()), phi(s.size()), wn(s.size()), nl(3 * s.size());
        std::array<std::vector<double>, 6> tau;
        for (auto& v : tau) v.resize(3 * s.size());
        for (std::size_t i = 0; i < s.size(); ++i) {
          const sim::Snapshot& x = s[i].snapshot;
          t[i] = s[i].t;
          to[i] = s[i].t_orbits;
          beta[i] = s[i].beta;
          phi[i] = s[i].phi;
          wn[i] = x.omega_n;
          const std::array<const Eigen::Vector3d*, 7> vs{
              &x.n_L,        &x.tau_aero_L,    &x.tau_solar_L,    &x.tau_gravity_L,
              &x.tau_spin_L, &x.tau_damping_L, &x.tau_potential_L};
          for (int a = 0; a < 3; ++a) {
            nl[3 * i + a] = (*vs[0])[a];
            for (std::size_t k = 0; k < 6; ++k) tau[k][3 * i + a] = (*vs[k + 1])[a];
          }
        }
        py::dict d;
        d["t"] = owned_array(std::move(t), {n});
        d["t_orbits"] = owned_array(std::move(to), {n});
        d["beta"] = owned_array(std::move(beta), {n});
        d["phi"] = owned_array(std::move(phi), {n});
        d["n_L"] = owned_array(std::move(nl), {n, 3});
        d["omega_n"] = owned_array(std::move(wn), {n});
        const char* names[] = {"tau_aero", "tau_solar", "tau_gravity", "tau_spin", "tau_damping", "tau_potential"};
        for (std::size_t k = 0; k < 6; ++k) d[names[k]] = owned_array(std::move(tau[k]), {n, 3});
        const Eigen::Vector3d& ref = r.metrics_options.reference_L;
        d["reference_L"] = vector3(ref);
        d["metrics"] = to_python(output::metrics_document(spec, r.metrics));
        d["rhs_calls"] = r.trajectory.rhs_calls;
        // The angle from the reference [rad], as the metrics and pointing_error.png measure it.
        d["pointing_error"] = owned_array(sim::pointing_errors(r.trajectory, ref), {n});
        // What `sailcone simulate` prints and its trajectory.csv (Simulation's repr, to_frame()).
        d["text"] = output::metrics_text(r.metrics);
        d["csv"] = written([&](std::ostream& out) { output::write_trajectory_csv(out, r.trajectory); });
        return d;
      },
      py::arg("config"));

  m.def(
      "_monte_carlo",
      [](const py::object& config, std::optional<std::size_t> runs, std::optional<std::uint64_t> seed,
         std::optional<unsigned> threads, const py::object& progress) {
        const config::SimulationSpec spec = simulation_spec(config);
        MonteCarloOptions o;
        o.runs = runs;
        o.seed = seed;
        o.threads = threads.value_or(0);
        if (threads && *threads == 0) throw sailcone::input_error("threads: must be an integer in [1, 1024], got '0'");
        o.validate(spec);
        // Python's signals are seen only with the GIL: the calling thread asks between its runs.
        o.cancel = [] { return interrupted(); };
        if (!progress.is_none()) o.progress = progress_hook(progress);
        MonteCarloRun r;
        {
          const py::gil_scoped_release release;
          r = monte_carlo(spec, o);
        }
        return job_parts(to_python(output::monte_carlo_document(spec, r)), output::monte_carlo_text(r),
                         written([&](std::ostream& out) { output::write_monte_carlo_csv(out, r); }));
      },
      py::arg("config"), py::arg("runs") = py::none(), py::arg("seed") = py::none(), py::arg("threads") = py::none(),
      py::arg("progress") = py::none());
}

}  // namespace sailcone::python
