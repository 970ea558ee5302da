#include "sailcone/api/method.hpp"

#include "sailcone/numeric/verification.hpp"

namespace sailcone {

std::string_view method_label(Method m) {
  return m == Method::closed_form ? "closed_form" : "numerical";
}

MethodChoice choose_method(const Case& c) {
  const numeric::Applicability a = numeric::closed_form_applicability(c.coefficients, c.sun);
  return {a.applicable ? Method::closed_form : Method::numerical, a.reason};
}

}  // namespace sailcone
