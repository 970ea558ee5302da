#include "sailcone/periodic/rhs_budget.hpp"
#include "sailcone/exceptions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <fmt/format.h>

namespace sailcone::periodic {

namespace {
thread_local std::uint64_t count = 0;
thread_local std::uint64_t stop_at = std::numeric_limits<std::uint64_t>::max();
thread_local const RhsBudget* owner = nullptr;           ///< the budget whose limit stop_at is
thread_local const RhsBudget::Shared* shared = nullptr;  ///< the shared budget this thread's task charges
thread_local std::uint64_t shared_pending = 0;           ///< evaluations not yet charged to it
// Charged in batches: one atomic add per evaluation would cost the two threads of a periodic
// analysis a tenth of their time on the contended line; the overshoot is a batch per thread.
constexpr std::uint64_t shared_batch = 64;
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
  exceeded(used());
}

void RhsBudget::exceeded(std::uint64_t used) const {
  throw budget_exceeded(
      fmt::format("{}: {} stopped after {:.3g} right-hand-side evaluations, the limit; raise {} "
                  "to let it go on",
                  key_, what_, static_cast<double>(used), key_));
}

RhsBudget::Shared::Shared()
    : parent_(shared),
      budget_(parent_ == nullptr ? owner : nullptr),
      budget_used_(budget_ != nullptr ? budget_->used() : 0),
      left_(parent_ != nullptr || stop_at == std::numeric_limits<std::uint64_t>::max()
                ? std::numeric_limits<std::uint64_t>::max()
                : stop_at - count) {}

RhsBudget::Shared::~Shared() {
  // Back on its thread: the thread's count includes what the tasks did, wherever they ran (a
  // nested one's tasks were charged to the enclosing task's count already).
  if (parent_ == nullptr) count += used();
}

void RhsBudget::Shared::charge(std::uint64_t n) const {
  const std::uint64_t total = used_.fetch_add(n, std::memory_order_relaxed) + n;
  if (parent_ != nullptr) {
    parent_->charge(n);
  } else if (total > left_ && budget_ != nullptr) {
    budget_->exceeded(budget_used_ + total);
  }
}

RhsBudget::Shared::Task::Task(const Shared& s)
    : saved_stop_(stop_at), saved_owner_(owner), saved_shared_(shared), saved_pending_(shared_pending), start_(count) {
  stop_at = std::numeric_limits<std::uint64_t>::max();
  owner = nullptr;
  shared = &s;
  shared_pending = 0;
}

RhsBudget::Shared::Task::~Task() {
  // What is pending is charged without the check: a destructor does not throw, and the
  // overshoot is less than a batch.
  for (const Shared* s = shared; s != nullptr && shared_pending > 0; s = s->parent_) {
    s->used_.fetch_add(shared_pending, std::memory_order_relaxed);
  }
  count = start_;  // the task's work is the shared count's, added to its thread at its end
  stop_at = saved_stop_;
  owner = saved_owner_;
  shared = saved_shared_;
  shared_pending = saved_pending_;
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
  if (shared != nullptr && ++shared_pending == shared_batch) {
    shared_pending = 0;
    shared->charge(shared_batch);
  }
}
}  // namespace detail

}  // namespace sailcone::periodic
