// sailcone — natural continuation of a periodic response in the size of the perturbation:
// lambda = 0 is the unperturbed case (the sun on the normal, no misalignment, the exact spin set
// point, the circle of the same semi-major axis), lambda = 1 the plant; every imperfection is
// scaled together. Newton from the previous point's nodes (secant-predicted), the step
// halved on failure down to 1/1024 and grown by 1.5 on success; a Newton that lands more than
// 0.3 (in |n|) from where it started has jumped to another response and counts as a failure.
// The raising rate of a response: Gauss' equation da/dt = (2 a^2 / h)(e sin nu F_r + (p/r) F_t)/m
// with the flat-plate solar force (model/solar_force, off in shadow) and drag at rho(r),
// averaged over the response's samples (uniform in time).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sailcone/model/design.hpp"
#include "sailcone/periodic/periodic_orbit.hpp"
#include "sailcone/sim/attitude_dynamics.hpp"

namespace sailcone::periodic {

/// The plant with every imperfection scaled by lambda in [0, 1] (throws std::invalid_argument
/// naming lambda outside).
[[nodiscard]] sim::Plant scaled_perturbation(const sim::Plant& plant, double lambda);

struct ContinuedResponse {
  std::optional<PeriodicOrbit> orbit;  ///< at lambda = 1, when reached
  double reached = 0.0;                ///< [-] the last lambda reached
  std::string reason;                  ///< why it stopped short
};

/// `start` (a state of the unperturbed case, e.g. an equilibrium) continued from lambda = 0 to 1.
/// The response at lambda = 1 is solved on ForcedSystem(plant) with `options`, so its samples
/// are sample_response's on that system (referenced_samples re-measures them).
[[nodiscard]] ContinuedResponse continue_from_unperturbed(const sim::Plant& plant, const ReducedState& start,
                                                          const PeriodicOptions& options = {});

/// [km/day] The orbit-averaged rate of change of the semi-major axis along one period of a
/// response of `plant` (samples uniform in time), for the physical design it was built from.
[[nodiscard]] double response_raise_rate(const model::Design& design, const sim::Plant& plant,
                                         const std::vector<ResponseSample>& samples);

}  // namespace sailcone::periodic
