#include "sailcone/numeric/nlopt_optimizer.hpp"
#include "sailcone/exceptions.hpp"

#include <exception>
#include <stdexcept>

#include <fmt/format.h>

namespace sailcone::numeric {

// Named, not anonymous: NloptOptimizer::Constraint holds a Context, and a member of an
// anonymous-namespace type draws -Wsubobject-linkage in a unity build.
namespace nlopt_detail {

/// What an NLopt failure means for the user, in words; NLopt's own code follows in brackets
/// for a bug report.
std::string failure_words(nlopt_result r) {
  const char* words = "it failed without saying why";
  switch (r) {
    case NLOPT_INVALID_ARGS:
      words =
          "it refused its bounds, start point or settings (a sailcone bug: please report it "
          "with the config)";
      break;
    case NLOPT_OUT_OF_MEMORY:
      words = "it ran out of memory";
      break;
    case NLOPT_ROUNDOFF_LIMITED:
      words = "rounding errors stopped its progress";
      break;
    case NLOPT_FORCED_STOP:
      words = "it was stopped";
      break;
    default:
      break;
  }
  return fmt::format("{} [{}]", words, nlopt_result_text(r));
}

void check(nlopt_result r, const char* what) {
  if (r < 0) throw analysis_error(fmt::format("the optimizer could not be set up ({}): {}", what, failure_words(r)));
}

struct Context {
  const Objective* f;
  nlopt_opt opt;
  int evaluations;
  std::exception_ptr error;
  /// The point handed to the callable, its storage kept from call to call (a new vector at
  /// each call was a 20th of the design optimization's time, in malloc and free).
  std::vector<double> x{};
};

double trampoline(unsigned n, const double* x, double* grad, void* data) {
  auto* ctx = static_cast<Context*>(data);
  (void)grad;  // gradient-free algorithms only
  ++ctx->evaluations;
  // An exception must not unwind through NLopt's C frames: keep it, stop, rethrow after.
  try {
    ctx->x.assign(x, x + n);
    return (*ctx->f)(ctx->x);
  } catch (...) {
    ctx->error = std::current_exception();
    nlopt_force_stop(ctx->opt);
    return 0.0;
  }
}

}  // namespace nlopt_detail

using nlopt_detail::check;
using nlopt_detail::Context;
using nlopt_detail::trampoline;

struct NloptOptimizer::Constraint {
  Objective c;
  Context ctx;
};

std::string nlopt_result_text(nlopt_result r) {
  const char* s = nlopt_result_to_string(r);
  return s ? std::string(s) : fmt::format("unknown NLopt result {}", static_cast<int>(r));
}

NloptOptimizer::NloptOptimizer(nlopt_algorithm algorithm, unsigned dimension)
    : opt_(nlopt_create(algorithm, dimension)), dimension_(dimension) {
  if (!opt_) {
    throw analysis_error(fmt::format("NLopt could not create algorithm {} in {} dimensions",
                                     nlopt_algorithm_name(algorithm), dimension));
  }
}

void NloptOptimizer::set_bounds(const std::vector<double>& lower, const std::vector<double>& upper) {
  if (lower.size() != dimension_ || upper.size() != dimension_) {
    throw input_error("NLopt bounds: dimension mismatch");
  }
  check(nlopt_set_lower_bounds(opt_.get(), lower.data()), "set_lower_bounds");
  check(nlopt_set_upper_bounds(opt_.get(), upper.data()), "set_upper_bounds");
}

void NloptOptimizer::set_max_evaluations(int n) {
  check(nlopt_set_maxeval(opt_.get(), n), "set_maxeval");
}
void NloptOptimizer::set_relative_x_tolerance(double tol) {
  check(nlopt_set_xtol_rel(opt_.get(), tol), "set_xtol_rel");
}
void NloptOptimizer::set_max_time(double seconds) {
  check(nlopt_set_maxtime(opt_.get(), seconds), "set_maxtime");
}

void NloptOptimizer::add_inequality_constraint(Objective c, double tol) {
  auto k = std::make_shared<Constraint>(Constraint{std::move(c), Context{nullptr, opt_.get(), 0, nullptr, {}}});
  k->ctx.f = &k->c;
  check(nlopt_add_inequality_constraint(opt_.get(), &trampoline, &k->ctx, tol), "add_inequality_constraint");
  constraints_.push_back(std::move(k));
}

std::string NloptOptimizer::algorithm_name() const {
  return nlopt_algorithm_name(nlopt_get_algorithm(opt_.get()));
}

OptimizationResult NloptOptimizer::maximize(const Objective& f, std::vector<double> x0) {
  if (x0.size() != dimension_) throw input_error("NLopt start point: dimension mismatch");
  Context ctx{&f, opt_.get(), 0, nullptr, {}};
  check(nlopt_set_max_objective(opt_.get(), &trampoline, &ctx), "set_max_objective");
  double value = 0.0;
  const nlopt_result r = nlopt_optimize(opt_.get(), x0.data(), &value);
  if (ctx.error) std::rethrow_exception(ctx.error);
  for (const auto& k : constraints_) {
    if (k->ctx.error) std::rethrow_exception(k->ctx.error);
  }
  // Stopping on the evaluation or time budget is a normal end for a global search.
  if (r < 0 && r != NLOPT_ROUNDOFF_LIMITED) {
    throw analysis_error(
        fmt::format("the optimizer ({}) did not finish: {}", algorithm_name(), nlopt_detail::failure_words(r)));
  }
  return {x0, value, r, nlopt_result_text(r), ctx.evaluations};
}

}  // namespace sailcone::numeric
