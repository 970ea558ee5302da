// libFuzzer target: a physical uncertainty box (config/uncertainty_config's "sailcraft" and
// "environment" keys, as `min-gain --uncertainty`, `season --uncertainty` and
// `trade.uncertainty` read them) around the paper's design. Any input must end in a box or a
// std::invalid_argument that names an `uncertainty` key. A box must be finite and ordered
// (lower <= upper, the nominal inside unless the check is skipped), and its map to the six
// coefficients must give a finite parameter set or "no rigid body" at the nominal point and at
// every corner, never an exception. Anything else is a finding.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "sailcone/config/case_config.hpp"
#include "sailcone/config/json_reader.hpp"
#include "sailcone/config/uncertainty_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sailcone;
  static const Case c = config::default_case();
  static const double spin = -1.036 * c.coefficients.orbit_rate;
  if (size == 0) return 0;
  // The first byte chooses the nominal check (min-gain requires it; season and trade skip it).
  const auto check = (data[0] & 1u) ? config::NominalCheck::skipped : config::NominalCheck::required;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const control::UncertaintyBox box =
        config::parse_uncertainty_box(config::parse_json_text(text, "uncertainty", "fuzz"), c, spin, check);
    const std::size_t d = box.dimensions();
    if (box.lower.size() != d || box.upper.size() != d || box.nominal.size() != d) std::abort();
    for (std::size_t i = 0; i < d; ++i) {
      if (!std::isfinite(box.lower[i]) || !std::isfinite(box.upper[i])) std::abort();
      if (!(box.lower[i] <= box.upper[i])) std::abort();
      if (check == config::NominalCheck::required &&
          !(box.lower[i] <= box.nominal[i] && box.nominal[i] <= box.upper[i])) {
        std::abort();
      }
    }
    auto finite_or_none = [&](const std::vector<double>& x) {
      const auto p = box.to_parameters(x);
      if (!p) return;
      for (const double v : *p) {
        if (!std::isfinite(v)) std::abort();
      }
    };
    if (check == config::NominalCheck::required) finite_or_none(box.nominal);
    for (std::size_t mask = 0; d <= 10 && mask < (std::size_t{1} << d); ++mask) {
      std::vector<double> x(d);
      for (std::size_t i = 0; i < d; ++i) x[i] = (mask >> i) & 1u ? box.upper[i] : box.lower[i];
      finite_or_none(x);
    }
  } catch (const std::invalid_argument& e) {
    if (std::string_view(e.what()).rfind("uncertainty", 0) != 0) std::abort();
  }
  return 0;
}
