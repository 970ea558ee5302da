// sailcone — a thin owner of an NLopt optimizer (C API). The handle lives in a unique_ptr
// with nlopt_destroy; every nlopt_set_* return is checked and turned into text; the
// objective is any callable. Used for the robust-gain worst case (control/robust_gain).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlopt.h>

namespace sailcone::numeric {

/// Objective: value at x (gradient-free algorithms only).
using Objective = std::function<double(const std::vector<double>& x)>;

struct OptimizationResult {
  std::vector<double> x;  ///< best point
  double value;           ///< objective there
  nlopt_result code;      ///< NLopt's result code
  std::string code_text;  ///< the code as text (nlopt_result_to_string)
  int evaluations;        ///< objective calls
};

class NloptOptimizer {
 public:
  /// Throws std::runtime_error if NLopt cannot create the optimizer.
  NloptOptimizer(nlopt_algorithm algorithm, unsigned dimension);

  void set_bounds(const std::vector<double>& lower, const std::vector<double>& upper);
  void set_max_evaluations(int n);
  void set_relative_x_tolerance(double tol);
  void set_max_time(double seconds);
  /// Adds the constraint c(x) <= 0 (to tolerance `tol`), for algorithms that take one
  /// (e.g. LN_COBYLA); NLopt's refusal throws with its result text.
  void add_inequality_constraint(Objective c, double tol);
  /// Maximizes f from x0 (inside the bounds). NLopt failures (negative codes other than
  /// reaching a stop criterion) throw std::runtime_error with the code's text.
  [[nodiscard]] OptimizationResult maximize(const Objective& f, std::vector<double> x0);

  [[nodiscard]] std::string algorithm_name() const;

 private:
  struct Deleter {
    void operator()(nlopt_opt o) const { nlopt_destroy(o); }
  };
  struct Constraint;
  std::unique_ptr<std::remove_pointer_t<nlopt_opt>, Deleter> opt_;
  unsigned dimension_;
  // Stable addresses: NLopt keeps a pointer to each constraint's context.
  std::vector<std::shared_ptr<Constraint>> constraints_;
};

/// "NLOPT_SUCCESS" ... as text; "unknown NLopt result N" for anything else.
[[nodiscard]] std::string nlopt_result_text(nlopt_result r);

}  // namespace sailcone::numeric
