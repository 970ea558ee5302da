// sailcone — template configs, one per kind of job (`sailcone init KIND`): a physical case, a
// coefficients case (Eqs. 17-24 given directly), a simulation (Fig. 7), a Monte Carlo study
// (Fig. 8's spread), a trade study, a periodic-response analysis (Fig. 8) and a season (Fig. 8's
// design on a dawn-dusk orbit). Each runs as it is and explains its keys in its
// `description` (JSON has no comments); the files are templates/*.json, embedded at build time.
#pragma once

#include <array>
#include <string_view>

namespace sailcone::config {

/// The kinds, in the order `init --help` lists them.
inline constexpr std::array<std::string_view, 7> template_kinds{"case",  "coefficients", "simulation", "monte-carlo",
                                                                "trade", "periodic",     "season"};

/// The template's text. Throws std::invalid_argument naming the kinds for any other.
[[nodiscard]] std::string_view template_config(std::string_view kind);

/// The command that runs a template of that kind ("sailcone simulate FILE --out DIR", ...).
[[nodiscard]] std::string_view template_command(std::string_view kind);

}  // namespace sailcone::config
