// libFuzzer target: the uncertainty file of `min-gain --uncertainty` (config/uncertainty_config),
// read as the CLI reads it (the key-tracking parser, then the box). Any input must end in a
// box or a std::invalid_argument. A box must be finite, ordered (lower <= nominal <= upper in
// every parameter) and physical where the CLI relies on it (inertias positive, I_n <= 2 I_T
// at both corners of the inertia box). Anything else is a finding.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "sailcone/config/case_config.hpp"
#include "sailcone/config/json_reader.hpp"
#include "sailcone/config/uncertainty_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sailcone;
  static const model::Coefficients k = config::default_case().coefficients;
  // The CLI's nominal at the paper's spin of Fig. 7 (omega_no/omega_o = -1.036).
  static const std::array<double, 6> nominal{
      k.tau_am, k.tau_sm, k.inertia_normal, k.inertia_transverse, k.orbit_rate, -1.036 * k.orbit_rate};
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const control::ParameterBox box =
        config::parse_uncertainty(config::parse_json_text(text, "uncertainty", "fuzz"), nominal);
    for (std::size_t i = 0; i < 6; ++i) {
      if (!std::isfinite(box.lower[i]) || !std::isfinite(box.upper[i])) std::abort();
      if (!(box.lower[i] <= box.nominal[i] && box.nominal[i] <= box.upper[i])) std::abort();
      if (box.nominal[i] != nominal[i]) std::abort();
    }
    if (!(box.lower[2] > 0.0 && box.lower[3] > 0.0 && box.lower[4] > 0.0)) std::abort();
    if (!(box.lower[0] >= 0.0 && box.lower[1] >= 0.0)) std::abort();
    if (box.upper[2] > 2.0 * box.lower[3]) std::abort();  // a corner that is no rigid body
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
