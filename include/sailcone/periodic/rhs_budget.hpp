// sailcone — a bound on the work of the periodic engine. Every right-hand side of the
// reduced dynamics (periodic::ForcedSystem::rate, Eqs. 1-10 with the torques of Eqs. 17-24
// and 65-70) is counted on the thread that evaluates it; an RhsBudget in scope caps that count,
// so that a run whose cost was not foreseen (a spin 1e4 times the orbit rate, a misalignment
// that drives the spin away, an eccentric orbit) stops with the key to change rather than
// running for an hour. Counts, not seconds: the bound is the same on every machine.
#pragma once

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "sailcone/exceptions.hpp"

namespace sailcone::periodic {

/// Right-hand sides evaluated on this thread since it started.
[[nodiscard]] std::uint64_t rhs_evaluations();

/// The work passed the limit of the innermost RhsBudget (an analysis result: it stopped).
class budget_exceeded : public analysis_error {
 public:
  using analysis_error::analysis_error;
};

/// While alive, this thread evaluates at most `limit` more right-hand sides (and no more than an
/// enclosing budget leaves); the next one throws budget_exceeded, whose message names `key`
/// (the setting that raises the limit) and `what` (the job that stopped).
class RhsBudget {
 public:
  /// Throws std::invalid_argument naming `key` unless limit >= 1 and finite.
  RhsBudget(double limit, std::string key, std::string what);
  ~RhsBudget();
  RhsBudget(const RhsBudget&) = delete;
  RhsBudget& operator=(const RhsBudget&) = delete;

  /// [-] evaluations on this thread since the budget began.
  [[nodiscard]] std::uint64_t used() const;
  [[nodiscard]] double limit() const { return limit_; }

  /// Called by the counter when the limit is reached; builds the message and throws.
  [[noreturn]] void exceeded() const;
  /// The same, for `used` evaluations counted on several threads (a Shared budget).
  [[noreturn]] void exceeded(std::uint64_t used) const;

  class Shared;

 private:
  double limit_;
  std::string key_;
  std::string what_;
  std::uint64_t start_;
  std::uint64_t previous_stop_;
  const RhsBudget* previous_;  ///< the owner of the limit before this one began
};

/// What this thread may still evaluate, shared by the threads of a parallel job (the starts of a
/// periodic analysis, the segments of a shooting evaluation): made on the job's thread, joined
/// by each task on whichever thread runs it, and charged by all of them to one atomic count, so
/// that the job as a whole keeps to the thread's budget. Made inside a task, it charges that
/// task's shared count (nested jobs). When it ends, on its thread, what the tasks used is added
/// to that thread's count (rhs_evaluations() and the budgets see the whole job's work).
class RhsBudget::Shared {
 public:
  Shared();  ///< of this thread's innermost limit (none: counted only)
  ~Shared();
  Shared(const Shared&) = delete;
  Shared& operator=(const Shared&) = delete;

  /// While alive, the right-hand sides of this thread are charged to the shared count (and to
  /// no budget of the thread's own).
  class Task {
   public:
    explicit Task(const Shared& shared);
    ~Task();
    Task(const Task&) = delete;
    Task& operator=(const Task&) = delete;

   private:
    std::uint64_t saved_stop_;
    const RhsBudget* saved_owner_;
    const Shared* saved_shared_;
    std::uint64_t saved_pending_;
    std::uint64_t start_;
  };

  /// [-] evaluations the tasks have charged so far.
  [[nodiscard]] std::uint64_t used() const { return used_.load(std::memory_order_relaxed); }
  /// `n` more evaluations of a task; throws budget_exceeded past what was left.
  void charge(std::uint64_t n) const;

 private:
  const Shared* parent_;       ///< the shared count of the task this one was made in, if any
  const RhsBudget* budget_;    ///< else the budget whose limit applies (null: none)
  std::uint64_t budget_used_;  ///< by the budget's thread before the tasks
  std::uint64_t left_;         ///< what the budget had left
  mutable std::atomic<std::uint64_t> used_{0};
};

namespace detail {
/// The counter ForcedSystem::rate calls: one more evaluation, and the budget's check.
void count_rhs();
}  // namespace detail

}  // namespace sailcone::periodic
