// sailcone — the diagram of `continue --all-branches` (api/equilibrium_diagram): every traced
// branch of equilibria against the parameter, cos beta (or beta) up, stable solid black and
// unstable dashed grey, every event marked and labelled by its kind (LP fold, BP branch point,
// H Hopf, BC border collision, X border crossing, NF nonsmooth fold). Draws what it is given.
#pragma once

#include <filesystem>
#include <string>

#include "sailcone/api/equilibrium_diagram.hpp"

namespace sailcone::plot {

/// The short label of an event kind on the diagram ("BC" for border_collision).
[[nodiscard]] std::string event_abbreviation(const std::string& type);

/// DIR/all_branches.{png,svg}; `beta`: beta [rad] up instead of cos beta.
void write_equilibrium_diagram_plot(const EquilibriumDiagramResult& r, bool beta, const std::string& title,
                                    const std::filesystem::path& dir);

}  // namespace sailcone::plot
