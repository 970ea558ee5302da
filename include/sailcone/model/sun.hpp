// sailcone — the sailcraft-to-sun direction s for the equilibrium analysis. Equilibria in L
// need s fixed in L, i.e. along the orbit normal (Sec. III.A: "the orbit is normal to the
// sun, s = o") or against it; any other direction cones in L at the orbit rate (Sec. V.D).
#pragma once

#include <optional>
#include <string_view>

#include <Eigen/Core>

namespace sailcone::model {

enum class SunDirection { orbit_normal, anti_orbit_normal };

[[nodiscard]] Eigen::Vector3d sun_vector_L(SunDirection s);
[[nodiscard]] std::string_view sun_direction_label(SunDirection s);
[[nodiscard]] std::optional<SunDirection> sun_direction_from_label(std::string_view s);

}  // namespace sailcone::model
