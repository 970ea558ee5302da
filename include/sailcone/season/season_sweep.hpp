// sailcone — a mission's season: over a span of dates, the orbit-periodic attitude
// response of a `simulate` config whose orbit is placed among the seasons (orbit.inclination_deg
// or "sun_synchronous", raan_deg or ltan_hours, epoch), continued from date to date.
// Per date (astro/mission_orbit): the sun's angle to the orbit normal and its azimuth from the
// node, after J2 has turned the node (and the perigee) since the epoch; the eclipse fraction.
// The response (periodic/periodic_orbit, shadow included): at the first date, the one the
// caller's StartFinder picks (the façade: the one the config's simulation settles on, else the
// first stable; api/season_analysis); after that, Newton from the previous
// date's nodes, halving the date step (to 1/32 of it) when Newton fails. A response that is
// still not found is lost; the attitude is then propagated 20 orbits from the last response
// under the new date's torques and shot from there: what it settles on (if anything) is the
// response followed from then on ("jump"). Changes between dates are events: a loss, a jump,
// and stability changes named by the multiplier that crossed the unit circle (real +1: fold,
// real -1: period doubling, complex: Neimark-Sacker).
// The raising rate: Gauss' equation da/dt = (2 a^2 / h)(e sin nu F_r + (p / r) F_t) / m for the
// flat-plate solar force (model/solar_force, off in shadow) plus drag at rho(r) (model/
// orbit_effect's drag), averaged over the response's period (uniform samples in time).
// A config whose response is quasi-periodic (a control torque tilted away from n, or a body that
// is not axisymmetric) is followed the same way as its invariant torus (periodic/
// invariant_torus): at the first date the one the caller's StartFinder gives (the façade: from
// the config's long simulation, api/quasi_periodic_response), after that by Newton from the
// previous date's torus on its chart, the date step halved while it fails; a lost torus is
// re-acquired by simulating the full rigid body settle_orbits from the last one and computing
// the torus from there. Its statistics are time averages over the torus (Birkhoff averages over
// the circle map), the raising rate among them; its stability is that of its normal Lyapunov
// exponents, and a change of it is named torus_neimark_sacker (the two largest exponents a pair)
// or torus_real_multiplier.
// The sun and the node are frozen within each date's period (they move < 1.1 deg per orbit).
// Solar pressure is the 1 AU value on every date (the +-3.4 % annual variation is left out).
#pragma once

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sailcone/config/simulation_config.hpp"
#include "sailcone/control/robust_gain.hpp"
#include "sailcone/periodic/invariant_torus.hpp"
#include "sailcone/periodic/periodic_orbit.hpp"
#include "sailcone/periodic/perturbation_continuation.hpp"

namespace sailcone::season {

/// The uncertainty box around a date's case (its activity and density) and the spin setpoint
/// [rad/s]: config::uncertainty_box_at builds one from the box's JSON.
using UncertaintyBoxAt = std::function<control::UncertaintyBox(const Case&, double)>;

struct SeasonOptions {
  std::optional<double> from_jd;  ///< [d] Julian date; default orbit.epoch
  std::optional<double> to_jd;    ///< [d]; default from + 365 d
  double step_days = 1.0;         ///< [d] in [1/24, 366]
  /// The robust gain per date (`season --uncertainty FILE --pointing-tol DEG`): the box read
  /// around each date's case (empty: none) and the tolerance [rad].
  UncertaintyBoxAt uncertainty;
  double pointing_tolerance = 0.0;
  int settle_orbits = 20;  ///< [-] orbits propagated to re-acquire a lost response
  periodic::PeriodicOptions solver;
  /// The invariant torus's options, for a config whose response is quasi-periodic (the dates
  /// after the first; the first date's torus is the StartFinder's).
  periodic::InvariantTorusOptions torus;
  /// Called with (dates done, dates) before each date and at the end; optional (the CLI's progress bar).
  std::function<void(std::size_t, std::size_t)> progress;
  void validate() const;  ///< throws std::invalid_argument naming the field (from, to, step_days)
};

/// The robust gain of the config's control target at one date: the closed-form model (sun on
/// the orbit normal) with that date's density (its solar activity and orbit geometry), over
/// the uncertainty box read around it.
struct SeasonRobust {
  std::string error;  ///< why the box or the search failed at this date
  bool found = false;
  bool confirmed = false;
  double gain = 0.0;                  ///< [N m/rad] the least robust k_n
  bool held = false;                  ///< the config's potential gain is at least that
  double worst_pointing_error = 0.0;  ///< [rad]
  std::vector<std::pair<std::string, double>> worst_point;
};

struct SeasonRecord {
  double jd;                                      ///< [d]
  std::string date;                               ///< ISO 8601 UTC
  double sun_angle_to_orbit_normal;               ///< [rad]
  double beta;                                    ///< [rad] sun angle to the orbit plane
  double sun_azimuth;                             ///< [rad] the sun's projection on the orbit plane, from the node
  double raan;                                    ///< [rad] at the date
  double eclipse_fraction;                        ///< [-]
  double eclipse_entry;                           ///< [rad] argument of latitude where the shadow begins (NaN: none)
  double eclipse_exit;                            ///< [rad] and ends
  bool found = false;                             ///< a response was followed to this date
  periodic::PeriodicOrbit orbit;                  ///< when found (an orbit-periodic response)
  std::optional<periodic::InvariantTorus> torus;  ///< when found on a quasi-periodic config, in place of `orbit`
  double pointing_error_mean = 0.0;               ///< [rad]
  double pointing_error_max = 0.0;                ///< [rad]
  double pointing_error_peak_to_peak = 0.0;       ///< [rad]
  double cone_mean = 0.0;                         ///< [rad] mean cone angle beta of n in L
  bool stable = false;
  double raise_rate_km_per_day = 0.0;  ///< [km/day] orbit average along the response
  int substeps = 1;                    ///< [-] date steps Newton needed to reach it
  bool jumped = false;                 ///< re-acquired on another response after a loss
  /// nrlmsise00: the activity and the orbit-average density at the date.
  std::optional<atmosphere::SolarActivity> activity;
  double density = std::nan("");       ///< [kg/m^3]
  std::optional<SeasonRobust> robust;  ///< with SeasonOptions::uncertainty
};

/// A record's verdict: its orbit's, or for a torus stable or unstable by its normal exponents.
[[nodiscard]] equilibria::Verdict record_verdict(const SeasonRecord& r);
/// [-] A record's largest Floquet multiplier modulus; for a torus exp(largest normal exponent),
/// the modulus of the per-orbit multiplier whose growth that exponent is.
[[nodiscard]] double record_max_multiplier_modulus(const SeasonRecord& r);

struct SeasonEvent {
  std::string type;   ///< lost, jump, found, fold, period_doubling, neimark_sacker, torus_neimark_sacker,
                      ///< torus_real_multiplier, stabilized
  std::size_t index;  ///< between records index - 1 and index
  std::string from_date, to_date;
  std::string detail;
};

struct SeasonInterval {
  std::size_t first, last;  ///< record indices, inclusive
};

struct SeasonAnalysis {
  std::vector<SeasonRecord> records;
  std::vector<SeasonEvent> events;
  std::vector<SeasonInterval> lost;      ///< runs of dates without a response
  std::vector<SeasonInterval> unstable;  ///< runs of dates with an unstable (or marginal) one
  Eigen::Vector3d reference_L;           ///< [-] what the pointing error is measured from
  std::string reference_source;
  std::string start;                  ///< how the first date's response was chosen
  bool quasi_periodic = false;        ///< the responses are invariant tori (records' `torus`), not orbit-periodic
  std::string quasi_periodic_reason;  ///< why (the key), when quasi_periodic
  double period;                      ///< [s] anomalistic period
  double seconds;                     ///< [s] wall time
};

/// The worst of a season, each with the record where it happens (an index into `records`):
/// the largest mean and peak-to-peak pointing errors, the slowest raising rate and the
/// largest Floquet multiplier modulus over the dates with a response, and the largest sun
/// angle to the orbit normal over every date (ties to the longer eclipse, as a trade ranks
/// its worst date). Empty where no date has a response.
struct SeasonWorst {
  std::size_t dates_found = 0;
  std::size_t dates_stable = 0;
  std::optional<std::size_t> pointing_error_mean;          ///< its largest [rad]
  std::optional<std::size_t> pointing_error_peak_to_peak;  ///< its largest [rad]
  std::optional<std::size_t> raise_rate;                   ///< the slowest [km/day] (finite rates only)
  std::optional<std::size_t> max_multiplier;               ///< the least stable
  std::optional<std::size_t> sun_angle;                    ///< the largest sun angle to the orbit normal
};
[[nodiscard]] SeasonWorst season_worst(const SeasonAnalysis& a);

/// The first date's response, as the caller chose it.
struct SeasonStart {
  double period = 0.0;                        ///< [s] anomalistic period
  std::vector<periodic::ReducedState> nodes;  ///< empty: no response at the first date
  /// A quasi-periodic config: its responses are tori, and `torus` is the first date's (none, or
  /// one that did not converge: no response at the first date); `nodes` is then unused.
  bool quasi_periodic = false;
  std::string quasi_periodic_reason;  ///< why (the key and the reason), when quasi_periodic
  std::optional<periodic::InvariantTorus> torus;
  Eigen::Vector3d reference_L = Eigen::Vector3d::Zero();  ///< [-] what the pointing error is measured from
  std::string reference_source;
  std::string start;  ///< how it was chosen, in words
};
/// Given the spec at the first date (sun placed, initial state set), its response.
using StartFinder = std::function<SeasonStart(const config::SimulationSpec& first_date)>;

/// Throws std::invalid_argument when the config's orbit is not placed (naming the keys), a date
/// is outside the ephemeris' range (naming the field: from, to), or the first dates estimate
/// more right-hand sides for the span than simulation.max_rhs_evaluations (naming that key);
/// periodic::budget_exceeded when the work passes 4 times that limit.
[[nodiscard]] SeasonAnalysis season_sweep(const config::SimulationSpec& spec, const SeasonOptions& options,
                                          const StartFinder& start);

/// The options with `from` (default orbit.epoch) and `to` (default `from` + 365 d) filled in
/// and checked: the orbit placed, both dates inside the ephemeris' range, `to` after `from`.
[[nodiscard]] SeasonOptions resolved_season_dates(const config::SimulationSpec& spec, const SeasonOptions& options);

/// The plant of the config at Julian date `jd` (the sun and perigee placed there).
[[nodiscard]] sim::Plant plant_at_date(const config::SimulationSpec& spec, double jd, std::string_view key);

// The raising rate of a response: periodic::response_raise_rate (periodic/perturbation_continuation).

}  // namespace sailcone::season
