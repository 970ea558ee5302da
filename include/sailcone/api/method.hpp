// sailcone façade — which engine answered: the closed forms of Eqs. (28)-(31) and
// (57)-(64), valid with the sun along the orbit normal (Sec. III), or the numerical engine
// (roots of the torque balance of Eq. 16 on the sphere, Hessian of V_2 and eigenvalues of
// the damped linearization), which the façade chooses wherever the closed forms do not apply.
#pragma once

#include <string>
#include <string_view>

#include "sailcone/model/case.hpp"

namespace sailcone {

enum class Method { closed_form, numerical };

/// "closed_form" or "numerical", as in the JSON `method` fields.
[[nodiscard]] std::string_view method_label(Method m);

/// Whether the closed forms apply to a case, and why not; the one place that decides.
struct MethodChoice {
  Method method;       ///< closed_form when they apply
  std::string reason;  ///< why they do not apply; empty when they do
  [[nodiscard]] bool closed_form() const { return method == Method::closed_form; }
};
[[nodiscard]] MethodChoice choose_method(const Case& c);

}  // namespace sailcone
