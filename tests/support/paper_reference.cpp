#include "support/paper_reference.hpp"

namespace sailcone::test {

model::Coefficients paper_coefficients() {
  return {paper::tau_am, paper::tau_sm, paper::inertia_normal, paper::inertia_transverse, paper::orbit_rate};
}

MinGainOptions paper_orbit_raiser() {
  MinGainOptions o;
  o.target.type = equilibria::EquilibriumType::iii_a_2;
  o.target.cos_beta_sign = +1;
  o.target.beta = 0.524;
  return o;
}

}  // namespace sailcone::test
