// sailcone — the design space of a trade study: a base design (Sec. II.B sailcraft, circular
// orbit, environment) and the axes swept over it (altitude, c.m. offset, sail area and mass,
// bus mass, C_D, f_s, atmosphere model, spin, target cone angle). The design space is the
// product of the axes; point i is decoded in mixed radix with the first axis slowest, so a
// point's index alone says what it is (the basis of thread-count-independent output, of
// resume and of the split across MPI ranks).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include <functional>

#include "sailcone/atmosphere/atmosphere.hpp"
#include "sailcone/control/robust_gain.hpp"
#include "sailcone/equilibria/equilibrium.hpp"
#include "sailcone/model/case.hpp"
#include "sailcone/model/design.hpp"
#include "sailcone/model/sun.hpp"

namespace sailcone::trade {

enum class Axis {
  altitude,           ///< [m]
  cm_offset,          ///< [m] r_c
  sail_area,          ///< [m^2]
  sail_mass,          ///< [kg]
  bus_mass,           ///< [kg]
  drag_coefficient,   ///< [-] C_D
  specular_fraction,  ///< [-] f_s
  atmosphere,         ///< model (values index atmosphere::AtmosphereModel)
  spin_ratio,         ///< [-] omega_no / omega_o at which the equilibria are listed
  target_beta,        ///< [rad] cone angle of the chosen target
  eccentricity,       ///< [-] e (mission geometry)
  inclination,        ///< [rad] config key trade.sweep.inclination_deg, in degrees
  ltan_hours,         ///< [h] local time of the ascending node
  epoch,              ///< [d] Julian date (config: ISO 8601 UTC dates)
  f107,               ///< [sfu] solar activity of the nrlmsise00 atmosphere: F10.7 = F10.7A, Ap the base's
};
inline constexpr std::size_t axis_count = 15;

/// The config key of an axis ("altitude", ..., "target_beta", "eccentricity", "inclination",
/// "ltan_hours", "epoch"); the inclination is given as trade.sweep.inclination_deg.
[[nodiscard]] std::string_view axis_key(Axis a);
/// Its SI unit ("m", "-", "rad", "" for the atmosphere).
[[nodiscard]] std::string_view axis_unit(Axis a);
[[nodiscard]] std::optional<Axis> axis_from_key(std::string_view key);

struct AxisValues {
  Axis axis;
  std::vector<double> values;  ///< SI; for the atmosphere, the model's enum value
};

/// Limits of the design optimization (trade/design_optimization).
struct OptimizationSpec {
  double gain_bound;                     ///< [N m/rad] largest control-potential gain k_n allowed
  std::optional<double> max_spin_ratio;  ///< [-] |omega_no / omega_o| allowed, if bounded
};

/// The season of each point off the paper's geometry (an eccentric or placed orbit): the dates
/// swept for the worst one (`trade.season`), and the controls the periodic analysis holds the
/// target with there.
struct SeasonSweepSpec {
  std::optional<double> from_jd;  ///< [d] default: the point's orbit.epoch
  std::optional<double> to_jd;    ///< [d] default: from + 365 d
  double step_days = 1.0;         ///< [d] the geometry's date step
  double gain_factor = 2.0;       ///< [-] k_n = gain_factor k_min of the target (on the circle)
  double spin_gain = 0.01;        ///< [N m s] k_s of Eq. (65) at the target's spin
};

/// The robust gain of each point's target (`trade.uncertainty`): the box read around each
/// point's case and commanded spin (the config layer supplies the reader, so that relative keys
/// move with each point's design) and the pointing tolerance.
struct RobustSweepSpec {
  std::function<control::UncertaintyBox(const model::Case& c, double spin)> box_at;
  double pointing_tolerance;  ///< [rad]
};

struct TradeSpec {
  model::Design base;  ///< every non-swept quantity
  model::SunDirection sun = model::SunDirection::orbit_normal;
  std::vector<AxisValues> axes;                            ///< swept axes in Axis order, each with >= 1 value
  std::optional<equilibria::EquilibriumType> target_type;  ///< type III target, beta from target_beta
  double damping_gain = 3e-3;                              ///< [N m s/rad] k_d for numerical eigenvalue verdicts
  std::optional<OptimizationSpec> optimization;
  /// Set when the base orbit or an axis leaves the paper's geometry (eccentric or placed).
  std::optional<SeasonSweepSpec> season;
  std::optional<RobustSweepSpec> robust;  ///< the target's robust k_min per point
};

/// Number of design points (product of the axis lengths).
[[nodiscard]] std::size_t point_count(const TradeSpec& spec);

/// One point of the design space, fully specified.
struct DesignPoint {
  std::size_t index;
  model::Design design;                              ///< density from the atmosphere when one is set
  double spin_ratio;                                 ///< [-]
  std::optional<double> target_beta;                 ///< [rad]
  std::array<std::size_t, axis_count> coordinate{};  ///< position along each axis of `axes` (0 if absent)
  bool mission = false;                              ///< the study has mission geometry (TradeSpec::season)
  /// [rad] the node's right ascension at the epoch, resolved (from ltan_hours when that was
  /// given); none for an orbit not placed.
  std::optional<double> raan;
};

/// Position of point `index` along each axis, by Axis slot (0 for an axis not swept).
[[nodiscard]] std::array<std::size_t, axis_count> point_coordinates(const TradeSpec& spec, std::size_t index);

/// Decodes point `index` (< point_count). Throws std::invalid_argument for a design the
/// atmosphere cannot serve (the key names the axis).
[[nodiscard]] DesignPoint design_point(const TradeSpec& spec, std::size_t index);

/// The value of `axis` at the point (its base value when not swept).
[[nodiscard]] double axis_value(const DesignPoint& p, Axis axis);

}  // namespace sailcone::trade
