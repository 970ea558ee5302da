// sailcone — JSON documents of the control analyses (sailcone.min_gain, schema version 1):
// the target, k_min by each method, the global picture at the chosen gain, the unique-
// stability gain search, the robust gain, and k_min along the branches. Every document
// states the gain convention (control/potential_control.hpp, ERRATA 9).
#pragma once

#include <optional>
#include <vector>

#include "sailcone/control/min_gain.hpp"
#include "sailcone/control/robust_gain.hpp"
#include "sailcone/io/json_output.hpp"

namespace sailcone::io {

struct MinGainReport {
  control::MinGainResult result;
  double damping_gain;                             ///< [N m s/rad]
  double chosen_gain;                              ///< [N m/rad] for the global picture
  control::GlobalPicture picture;
  std::optional<control::UniqueGainSearch> unique;
  std::optional<control::ParameterBox> box;
  std::optional<control::RobustGainResult> robust;
  double pointing_tolerance;                       ///< [rad] when robust
};

[[nodiscard]] ojson min_gain_document(const Case& c, const MinGainReport& r);
[[nodiscard]] ojson branch_gain_document(const Case& c, const std::vector<control::BranchGainCurve>& curves);
[[nodiscard]] std::string min_gain_text(const Case& c, const MinGainReport& r);

}  // namespace sailcone::io
