#include "sailcone/config/templates.hpp"
#include "sailcone/exceptions.hpp"

#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace sailcone::config {

// Generated from templates/*.json (CMakeLists.txt, sailcone_embed).
std::string_view template_case_text();
std::string_view template_coefficients_text();
std::string_view template_simulation_text();
std::string_view template_monte_carlo_text();
std::string_view template_trade_text();
std::string_view template_periodic_text();
std::string_view template_season_text();

namespace {

struct Template {
  std::string_view kind;
  std::string_view (*text)();
  std::string_view command;
};

constexpr std::array<Template, 7> templates{{
    {"case", template_case_text, "sailcone bifurcation --config FILE --out DIR"},
    {"coefficients", template_coefficients_text, "sailcone bifurcation --config FILE --out DIR"},
    {"simulation", template_simulation_text, "sailcone simulate FILE --out DIR"},
    {"monte-carlo", template_monte_carlo_text, "sailcone simulate FILE --monte-carlo --out DIR"},
    {"trade", template_trade_text, "sailcone trade FILE --out DIR"},
    {"periodic", template_periodic_text, "sailcone periodic FILE --out DIR"},
    {"season", template_season_text, "sailcone season FILE --step-days 30 --out DIR"},
}};

const Template& find(std::string_view kind) {
  for (const Template& t : templates) {
    if (t.kind == kind) return t;
  }
  std::string kinds;
  for (const std::string_view k : template_kinds) kinds += (kinds.empty() ? "" : ", ") + std::string(k);
  throw input_error(fmt::format("KIND: must be one of {}, got '{}'", kinds, kind));
}

}  // namespace

std::string_view template_config(std::string_view kind) {
  return find(kind).text();
}

std::string_view template_command(std::string_view kind) {
  return find(kind).command;
}

}  // namespace sailcone::config
