// A small trade config over the paper's design, shared by the trade tests.
#pragma once

#include <nlohmann/json.hpp>

#include "sailcone/config/trade_config.hpp"

namespace sailcone::test {

/// The paper's sailcraft with the Harris-Priester orbit-averaged density, swept over
/// altitude x c.m. offset, spin -1, target III.A.2 at 30 deg.
inline nlohmann::json small_trade_json(int altitudes = 6, int offsets = 5) {
  nlohmann::json j = {{"description", "test study"},
                      {"sailcraft",
                       {{"sail_area", 40.0},
                        {"sail_mass", 1.7},
                        {"bus_mass", 1.3},
                        {"cm_offset", 0.095},
                        {"drag_coefficient", 2.2},
                        {"specular_fraction", 0.45494383705809827}}},
                      {"orbit", {{"altitude", 700e3}}},
                      {"environment", {{"atmosphere", "harris_priester_orbit_average"}}},
                      {"trade",
                       {{"sweep",
                         {{"altitude", {{"from", 500e3}, {"to", 1000e3}, {"count", altitudes}}},
                          {"cm_offset", {{"from", 0.02}, {"to", 0.2}, {"count", offsets}}},
                          {"spin_ratio", -1.0},
                          {"target_beta_deg", 30.0}}},
                        {"target", "III.A.2"}}}};
  return j;
}

inline config::TradeConfig small_trade(int altitudes = 6, int offsets = 5) {
  return config::parse_trade(small_trade_json(altitudes, offsets), "test");
}

}  // namespace sailcone::test
