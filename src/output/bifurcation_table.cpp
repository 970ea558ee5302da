#include "sailcone/output/bifurcation_table.hpp"

#include <fmt/format.h>

#include "sailcone/equilibria/equilibrium.hpp"

namespace sailcone::output {

void write_bifurcation_csv(std::ostream& out, const BifurcationResult& r) {
  out << "spin_ratio,omega_n_rad_per_s,id,signed_id,type,cos_beta_sign,beta_rad,phi_rad,n_L_r,n_L_v,n_L_o,"
         "condition_1,margin_1_N_m,condition_2,margin_2_N_m,verdict,method\n";
  for (std::size_t i = 0; i < r.spin_ratios.size(); ++i) {
    const SpinAnalysis a = r.spin(i);
    for (const Equilibrium& e : a.equilibria) {
      const std::string signed_id = e.type ? equilibria::signed_type_id(*e.type, e.cos_beta_sign) : "unclassified";
      const std::string label = e.type ? std::string(equilibria::type_label(*e.type)) : std::string("none");
      std::string margins = ",,,";
      if (e.margins) {
        const auto& c = e.margins->conditions;
        margins = fmt::format("{},{},{},{}", c[0].id, c[0].value, c[1].id, c[1].value);
      }
      out << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", a.spin_ratio, a.omega_n, e.type_id(), signed_id,
                         label, e.cos_beta_sign, e.beta, e.phi, e.n_L.x(), e.n_L.y(), e.n_L.z(), margins,
                         equilibria::verdict_label(e.verdict),
                         e.method == Method::numerical ? "numerical" : "closed_form");
    }
  }
}

}  // namespace sailcone::output
