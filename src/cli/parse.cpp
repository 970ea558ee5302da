#include "sailcone/cli/parse.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <unistd.h>

#include <fmt/format.h>

#include "sailcone/api/cases.hpp"
#include "sailcone/constants.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/numeric/verification.hpp"

namespace sailcone::cli {

double parse_finite(std::string_view flag, const std::string& text) {
  return parse_finite_value(flag, text, "omega_no/omega_o");
}

double parse_finite_value(std::string_view flag, const std::string& text, std::string_view unit) {
  double v = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;  // from_chars takes no explicit plus sign
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last || !std::isfinite(v)) {
    throw input_error(fmt::format("{}: must be a finite number ({}), got '{}'", flag, unit, text));
  }
  return v;
}

double parse_angle(std::string_view flag, const std::string& text) {
  const std::size_t at = text.find("pi");
  if (at == std::string::npos) return parse_finite_value(flag, text, "rad, or a multiple of pi such as pi/2");
  auto bad = [&]() {
    return input_error(fmt::format(
        "{}: must be a finite number (rad) or a multiple of pi such as pi, -pi, pi/2, 3*pi/4, got '{}'", flag, text));
  };
  std::string coef = text.substr(0, at);
  std::string rest = text.substr(at + 2);
  if (!coef.empty() && coef.back() == '*') coef.pop_back();
  double c = 1.0;
  if (coef == "-" || coef == "+") {
    c = coef == "-" ? -1.0 : 1.0;
  } else if (!coef.empty()) {
    try {
      c = parse_finite_value(flag, coef, "rad");
    } catch (const std::invalid_argument&) {
      throw bad();
    }
  }
  double d = 1.0;
  if (!rest.empty()) {
    if (rest.front() != '/') throw bad();
    try {
      d = parse_finite_value(flag, rest.substr(1), "rad");
    } catch (const std::invalid_argument&) {
      throw bad();
    }
    if (d == 0.0) throw bad();
  }
  return c * constants::pi / d;
}

double parse_angle_deg(std::string_view flag, const std::string& text) {
  return parse_finite_value(flag, text, "deg") * constants::rad_per_deg;
}

long long parse_count(std::string_view flag, const std::string& text, long long lo, long long hi) {
  long long v = 0;
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), last, v);
  if (ec != std::errc() || ptr != last || v < lo || v > hi) {
    throw input_error(fmt::format("{}: must be an integer in [{}, {}], got '{}'", flag, lo, hi, text));
  }
  return v;
}

double parse_positive(std::string_view flag, const std::string& text, std::string_view unit, bool allow_zero) {
  const double v = parse_finite_value(flag, text, unit);
  if (allow_zero ? v < 0.0 : v <= 0.0) {
    throw input_error(fmt::format("{}: must be {} 0 [{}], got {}", flag, allow_zero ? ">=" : ">", unit, v));
  }
  return v;
}

double parse_damping_gain(const std::string& text) {
  if (text.empty()) return numeric::default_damping_gain;
  const double v = parse_finite_value("--damping-gain", text, "N m s/rad");
  if (!(v > 0.0)) throw input_error(fmt::format("--damping-gain: must be > 0 [N m s/rad], got {}", v));
  return v;
}

void warn_outside_closed_form_scope(const Case& c, std::ostream& err) {
  if (const auto note = model::closed_form_scope_note(c)) err << "warning: orbit: " << *note << "\n";
}

Case load_config(const std::string& path) {
  return path.empty() ? paper_example() : load_case(path);
}

std::function<void(std::size_t, std::size_t)> progress_bar(std::ostream& err) {
  if (!::isatty(STDERR_FILENO)) return {};
  const auto start = std::chrono::steady_clock::now();
  return [&err, start](std::size_t done, std::size_t total) {
    const double f = static_cast<double>(done) / static_cast<double>(total);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int width = 30;
    const int filled = static_cast<int>(f * width);
    err << fmt::format("\r[{}{}] {:5.1f} % {}/{}  {:.1f} s left ", std::string(static_cast<std::size_t>(filled), '#'),
                       std::string(static_cast<std::size_t>(width - filled), ' '), 100.0 * f, done, total,
                       f > 0.0 ? elapsed * (1.0 - f) / f : 0.0)
        << (done == total ? "\n" : "") << std::flush;
  };
}

}  // namespace sailcone::cli
