// sailcone — the plot of `sailcone min-damping` (api/min_damping). With several rotations:
// the stability boundary in the (misalignment rotation, k_d) plane, k_d on a log scale, the
// target stable above the curve; rotations stable over the whole range drawn at its bottom
// (down triangles), those unstable at its top drawn there (up triangles). With one rotation:
// the target's largest |mu| along the continuation in k_d, the unit circle and k_min marked.
#pragma once

#include <filesystem>
#include <string>

#include "sailcone/api/min_damping.hpp"

namespace sailcone::plot {

[[nodiscard]] std::string min_damping_script(const MinDampingResult& r, const std::string& title,
                                             const std::filesystem::path& png, const std::filesystem::path& svg);
/// DIR/min_damping.{png,svg}.
void write_min_damping_plot(const MinDampingResult& r, const std::string& title, const std::filesystem::path& dir);

}  // namespace sailcone::plot
