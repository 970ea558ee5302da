#include "support/paper_reference.hpp"

namespace sailcone::test {

model::Coefficients paper_coefficients() {
  return {paper::tau_am, paper::tau_sm, paper::inertia_normal, paper::inertia_transverse,
          paper::orbit_rate};
}

}  // namespace sailcone::test
