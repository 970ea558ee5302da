#include "sailcone/equilibria/equilibrium.hpp"

#include "sailcone/constants.hpp"

namespace sailcone::equilibria {

namespace {
struct TypeRow {
  EquilibriumType type;
  std::string_view label;
  std::string_view variant;
  std::string_view id;
  double phi;  // [rad]
};
constexpr std::array<TypeRow, 10> type_table{{
    {EquilibriumType::i_a, "I.A", "", "I.A", 0.0},
    {EquilibriumType::i_b, "I.B", "", "I.B", 0.0},
    {EquilibriumType::ii_a_1, "II.A.1", "", "II.A.1", 0.0},
    {EquilibriumType::ii_a_2, "II.A.2", "", "II.A.2", constants::pi},
    {EquilibriumType::ii_b_nadir, "II.B", "nadir", "II.B.nadir", constants::pi / 2},
    {EquilibriumType::ii_b_antinadir, "II.B", "antinadir", "II.B.antinadir", -constants::pi / 2},
    {EquilibriumType::iii_a_1, "III.A.1", "", "III.A.1", 0.0},
    {EquilibriumType::iii_a_2, "III.A.2", "", "III.A.2", constants::pi},
    {EquilibriumType::iii_b_plus, "III.B", "phi=+pi/2", "III.B(+pi/2)", constants::pi / 2},
    {EquilibriumType::iii_b_minus, "III.B", "phi=-pi/2", "III.B(-pi/2)", -constants::pi / 2},
}};
const TypeRow& row(EquilibriumType t) {
  return type_table[static_cast<std::size_t>(t)];
}
}  // namespace

std::string_view type_label(EquilibriumType t) {
  return row(t).label;
}
std::string_view type_variant(EquilibriumType t) {
  return row(t).variant;
}
std::string_view type_id(EquilibriumType t) {
  return row(t).id;
}
double type_clock_angle(EquilibriumType t) {
  return row(t).phi;
}

std::string signed_type_id(EquilibriumType t, int cos_beta_sign) {
  std::string id(type_id(t));
  if (is_type_iii(t)) id += cos_beta_sign > 0 ? "+" : "-";
  return id;
}

std::optional<EquilibriumType> type_from_id(std::string_view id) {
  for (const TypeRow& r : type_table) {
    if (r.id == id) return r.type;
  }
  return std::nullopt;
}

bool is_type_i(EquilibriumType t) {
  return t == EquilibriumType::i_a || t == EquilibriumType::i_b;
}
bool is_type_ii(EquilibriumType t) {
  return t == EquilibriumType::ii_a_1 || t == EquilibriumType::ii_a_2 || t == EquilibriumType::ii_b_nadir ||
         t == EquilibriumType::ii_b_antinadir;
}
bool is_type_iii(EquilibriumType t) {
  return !is_type_i(t) && !is_type_ii(t);
}

std::string_view verdict_label(Verdict v) {
  switch (v) {
    case Verdict::stable:
      return "stable";
    case Verdict::unstable:
      return "unstable";
    case Verdict::marginal:
      return "marginal";
  }
  return "unknown";
}

const Equilibrium* EquilibriumSet::find(EquilibriumType t, int cos_beta_sign) const {
  for (const Equilibrium& e : *this) {
    if (e.type == t && e.cos_beta_sign == cos_beta_sign) return &e;
  }
  return nullptr;
}

}  // namespace sailcone::equilibria
