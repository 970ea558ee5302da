// libFuzzer target: the trade-study config (io/trade_config). Any input must end in a valid
// TradeConfig or a std::invalid_argument; for a valid one with a small design space, the
// first and last points must analyse to a record that is valid JSON with finite numbers
// where numbers are due. Anything else is a finding.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "sailcone/config/trade_config.hpp"
#include "sailcone/output/trade_output.hpp"
#include "sailcone/trade/design_point.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(data, data + size);
  } catch (const nlohmann::json::exception&) {
    return 0;
  }
  try {
    const sailcone::config::TradeConfig tc = sailcone::config::parse_trade(j, "fuzz");
    const std::size_t n = sailcone::trade::point_count(tc.spec);
    if (n == 0) std::abort();
    // The numerical engine (sun off the normal) and the optimizer are slow: keep runs short.
    if (tc.spec.sun != sailcone::model::SunDirection::orbit_normal || n > 4096) return 0;
    for (const std::size_t i : {std::size_t{0}, n - 1}) {
      const auto r = sailcone::trade::evaluate_design_point(tc.spec, i);
      const std::string line = sailcone::output::trade_record(r);
      const auto rec = nlohmann::json::parse(line);  // throws (a finding) if not JSON
      if (rec.at("index").get<std::size_t>() != i) std::abort();
      if (r.error.empty() && !rec.at("coefficients").at("tau_am").is_number()) std::abort();
      (void)sailcone::output::digest_of_line(line.substr(0, line.size() - 1));
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
