// sailcone.linearize and sailcone.root_locus: the linear models of a simulate config's
// equilibria (A, B, C, D, A_open, K as numpy arrays, the modal table as columns) or its
// periodic responses' monodromy matrices, and the root locus in one gain (api/linear_analysis).
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "sailcone/api/linear_analysis.hpp"
#include "sailcone/config/simulation_config.hpp"
#include "sailcone/output/linear_output.hpp"

namespace sailcone::python {

namespace {

py::dict modes_columns(const std::vector<linear::Mode>& modes) {
  std::vector<std::complex<double>> ev;
  std::vector<double> wn, per_orbit, zeta, half, dbl;
  std::vector<std::string> name;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const linear::Mode& m : modes) {
    ev.push_back(m.eigenvalue);
    wn.push_back(m.natural_frequency);
    per_orbit.push_back(m.natural_frequency_per_orbit);
    zeta.push_back(m.damping_ratio);
    half.push_back(m.time_to_half_orbits.value_or(nan));
    dbl.push_back(m.time_to_double_orbits.value_or(nan));
    name.push_back(m.name);
  }
  py::dict d;
  d["eigenvalue"] = py::array(py::cast(ev));
  d["natural_frequency"] = py::array(py::cast(wn));
  d["natural_frequency_per_orbit"] = py::array(py::cast(per_orbit));
  d["damping_ratio"] = py::array(py::cast(zeta));
  d["time_to_half_orbits"] = py::array(py::cast(half));
  d["time_to_double_orbits"] = py::array(py::cast(dbl));
  d["name"] = name;
  return d;
}

std::vector<std::string> names_of(const std::vector<linear::Signal>& s) {
  std::vector<std::string> v;
  for (const linear::Signal& x : s) v.push_back(x.name);
  return v;
}

}  // namespace

void bind_linear(py::module_& m) {
  m.def(
      "_linearize",
      [](const py::object& config, std::optional<double> spin_ratio, std::optional<std::string> target) {
        const config::SimulationSpec spec = simulation_spec(config);
        LinearizeOptions o;
        o.spin_ratio = spin_ratio;
        o.target = target;
        o.validate();
        LinearAnalysis a;
        {
          const py::gil_scoped_release release;
          a = linearize(spec, o);
        }
        py::list eqs;
        for (const LinearEquilibrium& e : a.equilibria) {
          py::dict d;
          d["id"] = e.id;
          d["branch"] = e.branch;
          d["stable"] = e.verdict == equilibria::Verdict::stable;
          d["n_L"] = vector3(e.model.n_L);
          d["A"] = e.model.A;
          d["B"] = e.model.B;
          d["C"] = e.model.C;
          d["D"] = e.model.D;
          d["A_open"] = e.model.A_open;
          d["K"] = e.model.K;
          d["state_names"] = names_of(e.model.states);
          d["input_names"] = names_of(e.model.inputs);
          d["output_names"] = names_of(e.model.outputs);
          d["modes"] = modes_columns(e.modes);
          eqs.append(d);
        }
        py::list rs;
        for (const LinearResponse& r : a.responses) {
          py::dict d;
          d["index"] = r.index;
          d["monodromy"] = r.orbit.monodromy;
          d["period"] = r.orbit.period;
          d["modes"] = modes_columns(r.modes);
          rs.append(d);
        }
        py::dict out;
        out["equilibria"] = eqs;
        out["responses"] = rs;
        out["primary"] = a.primary ? py::cast(*a.primary) : py::none();
        out["document"] = to_python(output::linear_document(spec, a));
        // What `sailcone linearize` prints and its modes.csv (Linearization's repr, to_frame()).
        out["text"] = output::linear_text(a);
        out["csv"] = written([&](std::ostream& o) { output::write_modes_csv(o, a); });
        return out;
      },
      py::arg("config"), py::arg("spin_ratio") = py::none(), py::arg("target") = py::none());

  m.def(
      "_root_locus",
      [](const py::object& config, const std::string& gain, double from, double to, std::size_t points,
         std::optional<std::string> target, std::optional<double> spin_ratio) {
        const config::SimulationSpec spec = simulation_spec(config);
        RootLocusRequest q;
        q.locus.gain = linear::parse_gain(gain, "gain");
        q.locus.from = from;
        q.locus.to = to;
        q.locus.points = points;
        q.target = target;
        q.spin_ratio = spin_ratio;
        q.validate();
        RootLocusAnalysis r;
        {
          const py::gil_scoped_release release;
          r = root_locus(spec, q);
        }
        const auto& pts = r.locus.points;
        const std::size_t n = pts.empty() ? 0 : pts.front().eigenvalues.size();
        Eigen::MatrixXcd ev(static_cast<Eigen::Index>(pts.size()), static_cast<Eigen::Index>(n));
        std::vector<double> g, zeta, abscissa;
        for (std::size_t i = 0; i < pts.size(); ++i) {
          g.push_back(pts[i].gain);
          zeta.push_back(pts[i].least_damping_ratio);
          abscissa.push_back(pts[i].spectral_abscissa);
          for (std::size_t k = 0; k < n && k < pts[i].eigenvalues.size(); ++k) {
            ev(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = pts[i].eigenvalues[k];
          }
        }
        py::dict out;
        out["gain"] = py::array(py::cast(g));
        out["eigenvalues"] = ev;
        out["least_damping_ratio"] = py::array(py::cast(zeta));
        out["spectral_abscissa"] = py::array(py::cast(abscissa));
        py::list cr;
        for (const linear::Crossing& c : r.locus.crossings) {
          py::dict d;
          d["gain"] = c.gain;
          d["frequency"] = c.frequency;
          d["kind"] = c.kind;
          d["stabilizing"] = c.stabilizing();
          cr.append(d);
        }
        out["crossings"] = cr;
        out["target"] = r.target;
        out["document"] = to_python(output::root_locus_document(spec, r));
        // What `sailcone root-locus` prints and its root_locus.csv (RootLocus's repr, to_frame()).
        out["text"] = output::root_locus_text(r);
        out["csv"] = written([&](std::ostream& o) { output::write_root_locus_csv(o, r); });
        return out;
      },
      py::arg("config"), py::arg("gain"), py::arg("from_"), py::arg("to"), py::arg("points") = 200,
      py::arg("target") = py::none(), py::arg("spin_ratio") = py::none());
}

}  // namespace sailcone::python
