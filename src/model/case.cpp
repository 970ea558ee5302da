#include "sailcone/model/case.hpp"

namespace sailcone::model {

std::string_view source_label(CoefficientSource s) {
  return s == model::CoefficientSource::physical ? "physical" : "coefficients";
}

}  // namespace sailcone::model
