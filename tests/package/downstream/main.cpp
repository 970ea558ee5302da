// Prints the equilibria of the paper example at omega_no/omega_o = -1.036 through the façade.
#include <cstdio>

#include <sailcone/sailcone.hpp>

int main() {
  const sailcone::Case c = sailcone::paper_example();
  const sailcone::SpinAnalysis s = sailcone::analyze_spin(c, -1.036);
  std::printf("method %s, %zu equilibria\n", std::string(sailcone::method_label(s.method.method)).c_str(),
              s.equilibria.size());
  for (const auto& e : s.equilibria) {
    std::printf("%s %+d beta %.6f phi %.6f %s\n", e.type_id().c_str(), e.cos_beta_sign, e.beta, e.phi,
                std::string(sailcone::equilibria::verdict_label(e.verdict)).c_str());
  }
  return 0;
}
