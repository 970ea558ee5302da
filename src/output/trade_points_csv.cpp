#include "sailcone/output/trade_points_csv.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/exceptions.hpp"
#include "sailcone/output/io_error.hpp"

namespace sailcone::output {

namespace {

using nlohmann::json;

/// Column name and the JSON pointer it is read from (in the record).
struct Column {
  std::string_view name;
  std::string_view pointer;
};

// One table of the columns, so that the header and the rows cannot drift apart.
constexpr std::array<Column, 43> columns{{
    {"index", "/index"},
    {"altitude_m", "/inputs/altitude"},
    {"cm_offset_m", "/inputs/cm_offset"},
    {"sail_area_m2", "/inputs/sail_area"},
    {"sail_mass_kg", "/inputs/sail_mass"},
    {"bus_mass_kg", "/inputs/bus_mass"},
    {"drag_coefficient", "/inputs/drag_coefficient"},
    {"specular_fraction", "/inputs/specular_fraction"},
    {"atmosphere", "/inputs/atmosphere"},
    {"density_kg_per_m3", "/inputs/density"},
    {"spin_ratio", "/inputs/spin_ratio"},
    {"target_beta_rad", "/inputs/target_beta"},
    {"method", "/method"},
    {"tau_am_N_m", "/coefficients/tau_am"},
    {"tau_sm_N_m", "/coefficients/tau_sm"},
    {"tau_gm_N_m", "/coefficients/tau_gm"},
    {"inertia_normal_kg_m2", "/coefficients/inertia_normal"},
    {"inertia_transverse_kg_m2", "/coefficients/inertia_transverse"},
    {"orbit_rate_rad_per_s", "/coefficients/orbit_rate"},
    {"equilibria", ""},         // count
    {"stable_equilibria", ""},  // count
    {"class", "/class"},
    {"best_raising_id", "/best_raising/id"},
    {"best_raising_beta_rad", "/best_raising/beta"},
    {"best_raising_phi_rad", "/best_raising/phi"},
    {"best_raising_km_per_day", "/best_raising/km_per_day"},
    {"target_id", "/target/id"},
    {"target_spin_ratio", "/target/spin_ratio"},
    {"target_k_min_N_m_per_rad", "/target/k_min"},
    {"target_binding", "/target/binding"},
    {"target_verdict_without_control", "/target/verdict_without_control"},
    {"target_raises", "/target/raises"},
    {"target_km_per_day", "/target/km_per_day"},
    {"target_error", "/target/error"},
    {"optimum_found", "/optimum/found"},
    {"optimum_id", "/optimum/id"},
    {"optimum_beta_rad", "/optimum/beta"},
    {"optimum_spin_ratio", "/optimum/spin_ratio"},
    {"optimum_k_min_N_m_per_rad", "/optimum/k_min"},
    {"optimum_km_per_day", "/optimum/km_per_day"},
    {"optimum_active_constraint", "/optimum/active_constraint"},
    {"optimum_reason", "/optimum/reason"},
    {"error", "/error"},
}};

// Off the paper's geometry (a study with a season): the orbit and the worst date's figures.
constexpr std::array<Column, 17> season_columns{{
    {"eccentricity", "/inputs/eccentricity"},
    {"inclination_rad", "/inputs/inclination"},
    {"ltan_hours", "/inputs/ltan_hours"},
    {"raan_rad", "/inputs/raan"},
    {"epoch", "/inputs/epoch"},
    {"season_worst_date", "/season/worst_date"},
    {"season_sun_angle_to_orbit_normal_deg", "/season/sun_angle_to_orbit_normal_deg"},
    {"season_eclipse_fraction", "/season/eclipse_fraction"},
    {"season_potential_gain_N_m_per_rad", "/season/potential_gain"},
    {"season_found", "/season/found"},
    {"season_pointing_error_mean_deg", "/season/pointing_error_mean_deg"},
    {"season_pointing_error_peak_to_peak_deg", "/season/pointing_error_peak_to_peak_deg"},
    {"season_stable", "/season/stable"},
    {"season_max_multiplier_modulus", "/season/max_multiplier_modulus"},
    {"season_raise_rate_km_per_day", "/season/raise_rate_km_per_day"},
    {"season_reason", "/season/reason"},
    {"season_error", "/season/error"},
}};

// With a robust gain per point (trade.uncertainty): the target's robust k_min.
constexpr std::array<Column, 5> robust_columns{{
    {"robust_found", "/target/robust/found"},
    {"robust_confirmed", "/target/robust/confirmed"},
    {"robust_k_min_N_m_per_rad", "/target/robust/gain"},
    {"robust_worst_pointing_error_deg", "/target/robust/worst_pointing_error_deg"},
    {"robust_error", "/target/robust/error"},
}};

/// A CSV field: text quoted when it holds a comma, quote or line break (RFC 4180).
std::string field(const json& v) {
  if (v.is_null()) return {};
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_unsigned()) return fmt::format("{}", v.get<std::uint64_t>());
  if (v.is_number_integer()) return fmt::format("{}", v.get<std::int64_t>());
  if (v.is_number()) return fmt::format("{}", v.get<double>());
  const std::string s = v.is_string() ? v.get<std::string>() : v.dump();
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

/// The active columns: the table's, then the season's, then the robust ones; and each
/// pointer's column, for the one-pass reader.
struct ActiveColumns {
  std::vector<const Column*> cols;
  std::unordered_map<std::string, int> by_pointer;
  std::unordered_set<std::string> prefixes;  ///< the objects that hold a column ("/target", ...)
};

const ActiveColumns& active_columns(bool with_season, bool with_robust) {
  auto make = [](bool season, bool robust) {
    ActiveColumns a;
    for (const Column& c : columns) a.cols.push_back(&c);
    if (season)
      for (const Column& c : season_columns) a.cols.push_back(&c);
    if (robust)
      for (const Column& c : robust_columns) a.cols.push_back(&c);
    for (std::size_t i = 0; i < a.cols.size(); ++i) {
      const std::string_view p = a.cols[i]->pointer;
      if (p.empty()) continue;
      a.by_pointer.emplace(std::string(p), static_cast<int>(i));
      for (std::size_t k = p.find('/', 1); k != std::string_view::npos; k = p.find('/', k + 1)) {
        a.prefixes.emplace(p.substr(0, k));
      }
    }
    return a;
  };
  static const std::array<ActiveColumns, 4> all{make(false, false), make(true, false), make(false, true),
                                                make(true, true)};
  return all[(with_season ? 1u : 0u) + (with_robust ? 2u : 0u)];
}

}  // namespace

std::string points_csv_header(bool with_season, bool with_robust) {
  std::string h;
  for (const Column& c : columns) {
    if (!h.empty()) h.push_back(',');
    h.append(c.name);
  }
  if (with_season) {
    for (const Column& c : season_columns) {
      h.push_back(',');
      h.append(c.name);
    }
  }
  if (with_robust) {
    for (const Column& c : robust_columns) {
      h.push_back(',');
      h.append(c.name);
    }
  }
  h.push_back('\n');
  return h;
}

namespace {
/// The value a JSON pointer ("/target/k_min") names in `r`, or nullptr: one lookup per token,
/// without building a json_pointer per cell (the rows are made 10^5 times). The columns'
/// pointers name object keys and array indices and need no ~ escapes.
const json* at_pointer(const json& r, std::string_view pointer) {
  const json* v = &r;
  std::size_t pos = 1;
  while (pos <= pointer.size()) {
    const std::size_t end = std::min(pointer.find('/', pos), pointer.size());
    const std::string_view token = pointer.substr(pos, end - pos);
    if (v->is_object()) {
      const auto it = v->find(token);
      if (it == v->end()) return nullptr;
      v = &*it;
    } else if (v->is_array()) {
      std::size_t i = 0;
      for (const char ch : token) {
        if (ch < '0' || ch > '9') return nullptr;
        i = 10 * i + static_cast<std::size_t>(ch - '0');
      }
      if (token.empty() || i >= v->size()) return nullptr;
      v = &(*v)[i];
    } else {
      return nullptr;
    }
    pos = end + 1;
  }
  return v;
}
}  // namespace

std::string points_csv_row(const json& r, bool with_season, bool with_robust) {
  std::string row;
  const std::vector<const Column*>& cols = active_columns(with_season, with_robust).cols;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    const Column& c = *cols[i];
    std::string cell;
    if (c.name == "equilibria" || c.name == "stable_equilibria") {
      if (const auto e = r.find("equilibria"); e != r.end() && e->is_array()) {
        std::size_t n = 0;
        for (const json& q : *e) n += c.name == "equilibria" || q.value("verdict", "") == "stable";
        cell = fmt::format("{}", n);
      }
    } else if (const json* v = at_pointer(r, c.pointer)) {
      cell = field(*v);
    }
    if (i) row.push_back(',');
    row.append(cell);
  }
  row.push_back('\n');
  return row;
}

namespace {

/// A CSV field of text: quoted when it holds a comma, quote or line break, as field() does.
void append_text_field(std::string& cell, std::string_view s) {
  if (s.find_first_of(",\"\r\n") == std::string_view::npos) {
    cell.append(s);
    return;
  }
  cell.push_back('"');
  for (const char c : s) {
    if (c == '"') cell.push_back('"');
    cell.push_back(c);
  }
  cell.push_back('"');
}

/// One pass over a record's text: the cells of the columns it holds, and the equilibrium
/// counts. Subtrees that hold no column are stepped over without being read. False where the
/// line is not what the record writer writes (then the caller parses it).
class RecordScan {
 public:
  RecordScan(std::string_view line, const ActiveColumns& cols) : in_(line), cols_(cols) {
    cells_.resize(cols.cols.size());
    seen_.resize(cols.cols.size(), false);
    path_.reserve(64);
  }

  bool run() {
    if (!object()) return false;
    skip_space();
    return pos_ == in_.size();
  }
  [[nodiscard]] const std::vector<std::string>& cells() const { return cells_; }
  [[nodiscard]] bool has_equilibria() const { return equilibria_ >= 0; }
  [[nodiscard]] std::size_t equilibria() const { return static_cast<std::size_t>(equilibria_); }
  [[nodiscard]] std::size_t stable() const { return stable_; }

 private:
  void skip_space() {
    while (pos_ < in_.size() && (in_[pos_] == ' ' || in_[pos_] == '\n' || in_[pos_] == '\r' || in_[pos_] == '\t')) {
      ++pos_;
    }
  }
  bool eat(char c) {
    skip_space();
    if (pos_ < in_.size() && in_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  [[nodiscard]] char peek() {
    skip_space();
    return pos_ < in_.size() ? in_[pos_] : '\0';
  }
  /// A string's unescaped value (the writer's escapes: \" \\ and \u00XX; the others JSON has).
  bool string(std::string& out) {
    if (!eat('"')) return false;
    out.clear();
    while (pos_ < in_.size()) {
      const std::size_t run = in_.find_first_of("\"\\", pos_);
      if (run == std::string_view::npos) return false;
      for (std::size_t k = pos_; k < run; ++k) {
        if (static_cast<unsigned char>(in_[k]) < 0x20) return false;
      }
      out.append(in_.substr(pos_, run - pos_));
      pos_ = run + 1;
      if (in_[run] == '"') return true;
      if (pos_ >= in_.size()) return false;
      const char e = in_[pos_++];
      // JSON's short escapes, each for the character it stands for.
      constexpr std::string_view escaped = "\"\\/bfnrt", meant = "\"\\/\b\f\n\r\t";
      if (const std::size_t at = escaped.find(e); at != std::string_view::npos) {
        out.push_back(meant[at]);
        continue;
      }
      if (e != 'u') return false;
      if (pos_ + 4 > in_.size()) return false;
      unsigned v = 0;
      for (int k = 0; k < 4; ++k) {
        const char h = in_[pos_++];
        v <<= 4;
        if (h >= '0' && h <= '9')
          v |= static_cast<unsigned>(h - '0');
        else if (h >= 'a' && h <= 'f')
          v |= static_cast<unsigned>(h - 'a' + 10);
        else if (h >= 'A' && h <= 'F')
          v |= static_cast<unsigned>(h - 'A' + 10);
        else
          return false;
      }
      if (v >= 0x80) return false;  // past ASCII: the parse's UTF-8 encoding decides
      out.push_back(static_cast<char>(v));
    }
    return false;
  }
  /// A literal, or a number in JSON's grammar (anything else: the parse decides).
  bool scalar(std::string_view& text) {
    skip_space();
    const std::size_t start = pos_;
    if (in_.substr(pos_, 4) == "true" || in_.substr(pos_, 4) == "null") {
      pos_ += 4;
    } else if (in_.substr(pos_, 5) == "false") {
      pos_ += 5;
    } else {
      auto digit = [&] { return pos_ < in_.size() && in_[pos_] >= '0' && in_[pos_] <= '9'; };
      auto digits = [&] {
        if (!digit()) return false;
        while (digit()) ++pos_;
        return true;
      };
      if (pos_ < in_.size() && in_[pos_] == '-') ++pos_;
      if (pos_ < in_.size() && in_[pos_] == '0') {
        ++pos_;
      } else if (!digits()) {
        return false;
      }
      if (pos_ < in_.size() && in_[pos_] == '.') {
        ++pos_;
        if (!digits()) return false;
      }
      if (pos_ < in_.size() && (in_[pos_] == 'e' || in_[pos_] == 'E')) {
        ++pos_;
        if (pos_ < in_.size() && (in_[pos_] == '+' || in_[pos_] == '-')) ++pos_;
        if (!digits()) return false;
      }
    }
    text = in_.substr(start, pos_ - start);
    return true;
  }
  /// A number's cell as the parse gives it: an integer that fits 64 bits as that integer, any
  /// other number as the double it rounds to, printed shortest (the writer's own text, for the
  /// numbers it writes).
  static bool append_number(std::string& cell, std::string_view t) {
    const char* b = t.data();
    const char* e = t.data() + t.size();
    if (t.find_first_of(".eE") == std::string_view::npos) {
      if (t[0] == '-') {
        std::int64_t v = 0;
        if (const auto r = std::from_chars(b, e, v); r.ec == std::errc() && r.ptr == e) {
          fmt::format_to(std::back_inserter(cell), "{}", v);
          return true;
        }
      } else {
        std::uint64_t v = 0;
        if (const auto r = std::from_chars(b, e, v); r.ec == std::errc() && r.ptr == e) {
          fmt::format_to(std::back_inserter(cell), "{}", v);
          return true;
        }
      }
    }
    double v = 0.0;
    const auto r = std::from_chars(b, e, v);
    if (r.ec == std::errc::result_out_of_range) {
      // Below the doubles: zero, as strtod rounds; above them the parse refuses the line.
      const std::size_t x = t.find_first_of("eE");
      const bool tiny = x != std::string_view::npos && x + 1 < t.size() && t[x + 1] == '-';
      if (!tiny) return false;
      v = t[0] == '-' ? -0.0 : 0.0;
    }
    fmt::format_to(std::back_inserter(cell), "{}", v);
    return true;
  }
  /// Steps over a value that holds no column.
  bool skip() {
    const char c = peek();
    if (c == '"') return string(scratch_);
    if (c == '{' || c == '[') {
      const char close = c == '{' ? '}' : ']';
      ++pos_;
      if (eat(close)) return true;
      for (;;) {
        if (c == '{' && (!string(scratch_) || !eat(':'))) return false;
        if (!skip()) return false;
        if (eat(',')) continue;
        return eat(close);
      }
    }
    std::string_view t;
    return scalar(t);
  }
  /// The value at path_; its cell when a column names it.
  bool value() {
    const char c = peek();
    const auto col = cols_.by_pointer.find(path_);
    if (col != cols_.by_pointer.end()) {
      // A key given twice: the parse keeps one of them; let it decide.
      if (seen_[static_cast<std::size_t>(col->second)]) return false;
      seen_[static_cast<std::size_t>(col->second)] = true;
    }
    if (c == '{' || c == '[') {
      if (col != cols_.by_pointer.end()) return false;  // a column naming an object or array: the parse decides
      if (!cols_.prefixes.contains(path_)) return skip();
      return c == '{' ? object() : skip();
    }
    if (c == '"') {
      if (!string(scratch_)) return false;
      if (col != cols_.by_pointer.end()) append_text_field(cells_[static_cast<std::size_t>(col->second)], scratch_);
      return true;
    }
    std::string_view text;
    if (!scalar(text)) return false;
    if (col == cols_.by_pointer.end() || text == "null") return true;
    std::string& cell = cells_[static_cast<std::size_t>(col->second)];
    if (text == "true" || text == "false") {
      cell.append(text);
      return true;
    }
    return append_number(cell, text);
  }
  bool object() {
    if (!eat('{')) return false;
    if (eat('}')) return true;
    std::string key;
    for (;;) {
      if (!string(key) || !eat(':')) return false;
      const std::size_t len = path_.size();
      path_ += '/';
      path_ += key;
      const bool ok = path_ == "/equilibria" && peek() == '[' ? equilibria_array() : value();
      path_.resize(len);
      if (!ok) return false;
      if (eat(',')) continue;
      return eat('}');
    }
  }
  /// The top-level "equilibria": counted, and each element's verdict read.
  bool equilibria_array() {
    if (!eat('[') || equilibria_ >= 0) return false;
    equilibria_ = 0;
    if (eat(']')) return true;
    for (;;) {
      if (!eat('{')) return false;  // the parse's count reads each element's "verdict"
      if (!eat('}')) {
        for (;;) {
          if (!string(scratch_) || !eat(':')) return false;
          if (scratch_ == "verdict" && peek() == '"') {
            if (!string(scratch_)) return false;
            if (scratch_ == "stable") ++stable_;
          } else if (!skip()) {
            return false;
          }
          if (eat(',')) continue;
          if (!eat('}')) return false;
          break;
        }
      }
      ++equilibria_;
      if (eat(',')) continue;
      return eat(']');
    }
  }

  std::string_view in_;
  std::size_t pos_ = 0;
  const ActiveColumns& cols_;
  std::vector<std::string> cells_;
  std::vector<bool> seen_;
  std::string path_;
  std::string scratch_;
  long long equilibria_ = -1;
  std::size_t stable_ = 0;
};

}  // namespace

std::string points_csv_row_of_line(std::string_view line, bool with_season, bool with_robust) {
  const ActiveColumns& active = active_columns(with_season, with_robust);
  const std::vector<const Column*>& cols = active.cols;
  RecordScan scan(line, active);
  if (!scan.run()) return points_csv_row(json::parse(line), with_season, with_robust);
  std::string row;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (i) row.push_back(',');
    if (cols[i]->name == "equilibria" || cols[i]->name == "stable_equilibria") {
      if (scan.has_equilibria())
        fmt::format_to(std::back_inserter(row), "{}",
                       cols[i]->name == "equilibria" ? scan.equilibria() : scan.stable());
    } else {
      row.append(scan.cells()[i]);
    }
  }
  row.push_back('\n');
  return row;
}

void write_points_csv(const std::filesystem::path& records, std::ostream& csv, bool with_season, bool with_robust) {
  std::ifstream in(records);
  if (!in) throw io_error(fmt::format("cannot read '{}'", records.string()));
  csv << points_csv_header(with_season, with_robust);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    if (++n == 1 || line.empty()) continue;  // the header record
    std::string row;
    try {
      row = points_csv_row_of_line(line, with_season, with_robust);
    } catch (const json::exception& e) {
      throw analysis_error(fmt::format("{}: line {} is not a record: {}", records.string(), n, e.what()));
    }
    csv << row;
  }
  if (in.bad()) throw io_error(fmt::format("cannot read '{}'", records.string()));
}

}  // namespace sailcone::output
