// sailcone.bifurcation: the diagram of Fig. 4 as branches of numpy arrays (closed forms), or
// the numerical engine's table where the closed forms do not apply.
#include <pybind11/stl.h>

#include <sstream>

#include "bindings.hpp"
#include "convert.hpp"
#include "sailcone/api/bifurcation_curves.hpp"
#include "sailcone/api/bifurcation_sweep.hpp"
#include "sailcone/api/equilibrium_table.hpp"
#include "sailcone/output/bifurcation_table.hpp"
#include "sailcone/output/json_output.hpp"
#include "sailcone/output/text_report.hpp"

namespace sailcone::python {

namespace {

BifurcationOptions sweep_options(std::optional<double> spin_min, std::optional<double> spin_max, std::size_t points,
                                 double damping_gain) {
  BifurcationOptions o;
  o.spin_ratio_min = spin_min;
  o.spin_ratio_max = spin_max;
  o.points = points;
  o.damping_gain = damping_gain;
  return o;
}

}  // namespace

void bind_bifurcation(py::module_& m) {
  m.def(
      "_bifurcation_json",
      [](const Case& c, std::optional<double> spin_min, std::optional<double> spin_max, std::size_t points,
         double damping_gain) {
        const BifurcationOptions o = sweep_options(spin_min, spin_max, points, damping_gain);
        std::ostringstream out;
        {
          const py::gil_scoped_release release;
          output::write_bifurcation_document(out, c, bifurcation(c, o));
        }
        return out.str();
      },
      py::arg("case"), py::arg("spin_min") = py::none(), py::arg("spin_max") = py::none(), py::arg("points") = 2001,
      py::arg("damping_gain") = numeric::default_damping_gain);

  m.def(
      "_bifurcation",
      [](const Case& c, std::optional<double> spin_min, std::optional<double> spin_max, std::size_t points,
         double damping_gain) {
        const BifurcationOptions o = sweep_options(spin_min, spin_max, points, damping_gain);
        BifurcationResult r;
        std::optional<BifurcationCurves> curves;
        std::optional<EquilibriumTable> table;
        {
          const py::gil_scoped_release release;
          r = bifurcation(c, o);
          if (r.closed_form) {
            curves = bifurcation_curves(r, r.spin_ratios.size());  // every grid point, exact ends added
          } else {
            table = equilibrium_table(c, r.spin_ratios, SpinOptions{false, damping_gain});
          }
        }
        const double w_o = c.coefficients.orbit_rate;
        py::dict d;
        d["method"] = std::string(method_label(r.method.method));
        d["reason"] = r.method.reason;
        d["spin_ratio_min"] = r.spin_ratio_min;
        d["spin_ratio_max"] = r.spin_ratio_max;
        d["grid"] = owned_array(std::vector<double>(r.spin_ratios), {static_cast<py::ssize_t>(r.spin_ratios.size())});
        py::list branches;
        if (curves) {
          for (const BranchCurve& b : curves->branches) {
            std::vector<double> x, cb, beta;
            std::vector<std::uint8_t> st;
            for (const CurvePiece& p : b.pieces) {
              for (std::size_t i = 0; i < p.spin_ratio.size(); ++i) {
                // Consecutive pieces share their boundary sample: keep it once, with the verdict
                // of the piece that starts there (stable[i] holds from sample i to i + 1).
                if (!x.empty() && i == 0 && x.back() == p.spin_ratio[0]) {
                  st.back() = p.stable;
                  continue;
                }
                x.push_back(p.spin_ratio[i]);
                const double z = std::clamp(p.cos_beta[i], -1.0, 1.0);
                cb.push_back(z);
                beta.push_back(std::acos(z));
                st.push_back(p.stable);
              }
            }
            const auto n = static_cast<py::ssize_t>(x.size());
            py::dict bd;
            bd["id"] = std::string(equilibria::type_id(b.type));
            bd["signed_id"] = equilibria::is_type_iii(b.type) ? equilibria::signed_type_id(b.type, b.cos_beta_sign)
                                                              : std::string(equilibria::type_id(b.type));
            bd["cos_beta_sign"] = b.cos_beta_sign;
            bd["spin_ratio"] = owned_array(std::move(x), {n});
            bd["cos_beta"] = owned_array(std::move(cb), {n});
            bd["beta"] = owned_array(std::move(beta), {n});
            bd["stable"] = owned_array(std::move(st), {n}).attr("view")("bool");
            bd["end_spin_ratio"] =
                std::isnan(b.end_spin_ratio) ? py::object(py::none()) : py::object(py::float_(b.end_spin_ratio));
            bd["end_inside"] = b.end_inside;
            bd["threshold_spin_ratio"] =
                b.threshold_spin_ratio ? py::object(py::float_(*b.threshold_spin_ratio)) : py::object(py::none());
            branches.append(bd);
          }
          const auto& th = r.closed_form->type_i_thresholds;
          py::dict t;
          t["I.A"] = py::dict(py::arg("stable_above") = th.i_a_stable_above / w_o,
                              py::arg("binding") = std::string(th.i_a_binding));
          t["I.B"] = py::dict(py::arg("stable_below") = th.i_b_stable_below / w_o,
                              py::arg("binding") = std::string(th.i_b_binding));
          d["type_i_thresholds"] = t;
          py::dict ends;
          for (const equilibria::Branch& b : r.closed_form->branches) {
            py::dict e;
            e["end_equation"] = std::string(b.end_equation);
            e["spin_ratio"] = b.end_spin / w_o;
            e["exists"] = !b.degenerate && b.spin_lo < b.spin_hi;
            e["spin_ratio_lo"] = b.spin_lo / w_o;
            e["spin_ratio_hi"] = b.spin_hi / w_o;
            ends[py::str(equilibria::signed_type_id(b.type, b.cos_beta_sign))] = e;
          }
          d["branch_ends"] = ends;
          py::dict ii;
          ii["II.A.1"] = curves->ii_a_1_stable;
          ii["II.A.2"] = curves->ii_a_2_stable;
          ii["II.B"] = curves->ii_b_stable;
          d["type_ii_stable"] = ii;
          d["zero_spin_inside"] = curves->zero_spin_inside;
        }
        d["branches"] = branches;
        if (table) {
          const auto n = static_cast<py::ssize_t>(table->rows());
          py::dict td;
          td["spin_ratio"] = owned_array(std::move(table->spin_ratio), {n});
          td["type_code"] = owned_array(std::move(table->type), {n});
          td["beta"] = owned_array(std::move(table->beta), {n});
          td["n_L"] = owned_array(std::move(table->n_L), {n, 3});
          td["stable"] = owned_array(std::move(table->stable), {n}).attr("view")("bool");
          d["table"] = td;
        }
        // What the command prints, and its bifurcation.csv (Bifurcation's repr and to_frame()).
        d["text"] = output::bifurcation_summary_text(c, r);
        d["csv"] = written([&](std::ostream& out) { output::write_bifurcation_csv(out, r); });
        return d;
      },
      py::arg("case"), py::arg("spin_min") = py::none(), py::arg("spin_max") = py::none(), py::arg("points") = 2001,
      py::arg("damping_gain") = numeric::default_damping_gain);
}

}  // namespace sailcone::python
