#include "sailcone/periodic/rhs_budget.hpp"
#include "sailcone/exceptions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace sailcone::periodic {

namespace {
thread_local std::uint64_t count = 0;
thread_local std::uint64_t stop_at = std::numeric_limits<std::uint64_t>::max();
thread_local const RhsBudget* owner = nullptr;  ///< the budget whose limit stop_at is
}  // namespace

std::uint64_t rhs_evaluations() {
  return count;
}

RhsBudget::RhsBudget(double limit, std::string key, std::string what)
    : limit_(limit),
      key_(std::move(key)),
      what_(std::move(what)),
      start_(count),
      previous_stop_(stop_at),
      previous_(owner) {
  if (!(limit >= 1.0) || !std::isfinite(limit)) {
    throw input_error(fmt::format("{}: must be a finite number >= 1, got {}", key_, limit));
  }
  // 1e19 and more do not fit the counter: they mean no limit of this budget's own.
  const double room = static_cast<double>(std::numeric_limits<std::uint64_t>::max() - count);
  const std::uint64_t mine =
      limit >= room ? std::numeric_limits<std::uint64_t>::max() : count + static_cast<std::uint64_t>(limit);
  if (mine < stop_at) {
    stop_at = mine;
    owner = this;
  }
}

RhsBudget::~RhsBudget() {
  stop_at = previous_stop_;
  owner = previous_;
}

std::uint64_t RhsBudget::used() const {
  return count - start_;
}

void RhsBudget::exceeded() const {
  throw budget_exceeded(
      fmt::format("{}: {} stopped after {:.3g} right-hand-side evaluations, the limit; raise {} "
                  "to let it go on",
                  key_, what_, static_cast<double>(used()), key_));
}

namespace detail {
void count_rhs() {
  if (++count > stop_at) {
    --count;  // the evaluation that would pass the limit is not done
    // The budget that set the limit says what stopped (an enclosing one may have less left
    // than the innermost).
    if (owner != nullptr) owner->exceeded();
    throw budget_exceeded("the right-hand-side budget is spent");
  }
}
}  // namespace detail

}  // namespace sailcone::periodic
