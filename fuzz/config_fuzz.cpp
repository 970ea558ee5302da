// libFuzzer target: the config parser and validation layer (io/config). Any input must end
// in a valid Case or a std::invalid_argument; for a valid Case the closed-form analysis must
// give finite numbers. Anything else (another exception, a crash, a sanitizer report) is a
// finding.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "sailcone/config/case_config.hpp"
#include "sailcone/equilibria/closed_form.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The same parse as load_case_file, without the file.
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(data, data + size);
  } catch (const nlohmann::json::exception&) {
    return 0;
  }
  try {
    const sailcone::model::Case c = sailcone::config::parse_case(j, "fuzz");
    const auto& k = c.coefficients;
    for (double ratio : {-2.0, 0.0, 0.72, 1.5}) {
      for (const auto& e : sailcone::equilibria::closed_form_equilibria(k, ratio * k.orbit_rate)) {
        if (!std::isfinite(e.beta) || !std::isfinite(e.margins.conditions[0].value) ||
            !std::isfinite(e.margins.conditions[1].value)) {
          std::abort();  // a validated case must never give NaN
        }
      }
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
