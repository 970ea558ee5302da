// The bound on the periodic engine's work (periodic/rhs_budget): every right-hand side of
// ForcedSystem::rate is counted on its thread, a budget stops the one past its limit with the
// key to change, and an enclosing budget with less left is the one that stops it.
#include "sailcone/periodic/rhs_budget.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "sailcone/api/cases.hpp"
#include "sailcone/periodic/forced_system.hpp"
#include "sailcone/sim/attitude_dynamics.hpp"

namespace sailcone::periodic {
namespace {

ForcedSystem paper_system() {
  const model::Coefficients k = paper_example().coefficients;
  return ForcedSystem(sim::Plant{k, sim::axisymmetric_inertia(k.inertia_normal, k.inertia_transverse), {}, {}, {}});
}

Vector7 some_state() {
  Vector7 x = Vector7::Zero();
  x(2) = 1.0;
  return x;
}

TEST(RhsBudget, EveryRightHandSideIsCountedOnItsThread) {
  const ForcedSystem sys = paper_system();
  const std::uint64_t before = rhs_evaluations();
  for (int i = 0; i < 7; ++i) (void)sys.rate(0.1 * i, some_state());
  EXPECT_EQ(rhs_evaluations() - before, 7u);
  // Another thread has its own count: this one's does not move.
  std::uint64_t other = 0;
  std::thread t([&] {
    const std::uint64_t b = rhs_evaluations();
    (void)sys.rate(0.0, some_state());
    other = rhs_evaluations() - b;
  });
  t.join();
  EXPECT_EQ(other, 1u);
  EXPECT_EQ(rhs_evaluations() - before, 7u);
}

TEST(RhsBudget, TheEvaluationPastTheLimitStopsWithTheKey) {
  const ForcedSystem sys = paper_system();
  const RhsBudget b(5.0, "simulation.max_rhs_evaluations", "the test");
  for (int i = 0; i < 5; ++i) (void)sys.rate(0.0, some_state());
  EXPECT_EQ(b.used(), 5u);
  try {
    (void)sys.rate(0.0, some_state());
    FAIL() << "no throw";
  } catch (const budget_exceeded& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("simulation.max_rhs_evaluations"), std::string::npos) << m;
    EXPECT_NE(m.find("the test stopped after 5 right-hand-side evaluations"), std::string::npos) << m;
  }
  EXPECT_EQ(b.used(), 5u);  // the refused evaluation was not done
}

TEST(RhsBudget, AnEnclosingBudgetWithLessLeftIsTheOneThatStops) {
  const ForcedSystem sys = paper_system();
  const RhsBudget outer(3.0, "outer_key", "the outer job");
  (void)sys.rate(0.0, some_state());
  {
    const RhsBudget inner(100.0, "inner_key", "the inner job");
    (void)sys.rate(0.0, some_state());
    (void)sys.rate(0.0, some_state());
    try {
      (void)sys.rate(0.0, some_state());
      FAIL() << "no throw";
    } catch (const budget_exceeded& e) {
      EXPECT_NE(std::string(e.what()).find("outer_key"), std::string::npos) << e.what();
    }
  }
  // The inner budget's end restores the outer limit, which is spent.
  EXPECT_THROW((void)sys.rate(0.0, some_state()), budget_exceeded);
}

TEST(RhsBudget, AnInnerBudgetEndsAndTheWorkGoesOn) {
  const ForcedSystem sys = paper_system();
  {
    const RhsBudget inner(1.0, "inner_key", "the inner job");
    (void)sys.rate(0.0, some_state());
    EXPECT_THROW((void)sys.rate(0.0, some_state()), budget_exceeded);
  }
  EXPECT_NO_THROW((void)sys.rate(0.0, some_state()));
}

TEST(RhsBudget, TasksOnOtherThreadsShareTheBudgetAndTheirWorkCountsOnItsThread) {
  const ForcedSystem sys = paper_system();
  const RhsBudget b(1e6, "simulation.max_rhs_evaluations", "the shared job");
  (void)sys.rate(0.0, some_state());
  {
    const RhsBudget::Shared shared;
    auto work = [&](int n) {
      const RhsBudget::Shared::Task task(shared);
      for (int i = 0; i < n; ++i) (void)sys.rate(0.0, some_state());
    };
    std::thread t1(work, 1000), t2(work, 500);
    work(250);  // the budget's own thread is one of the workers
    t1.join();
    t2.join();
    EXPECT_EQ(shared.used(), 1750u);
    EXPECT_EQ(b.used(), 1u);  // the tasks' work is added when the shared budget ends
  }
  EXPECT_EQ(b.used(), 1751u);
}

TEST(RhsBudget, TasksOnSeveralThreadsStopTogetherAtTheSharedLimit) {
  const ForcedSystem sys = paper_system();
  const RhsBudget b(1000.0, "simulation.max_rhs_evaluations", "the shared job");
  const RhsBudget::Shared shared;
  // Each thread alone stays below the limit; together they pass it, and the one that does is
  // stopped with the budget's key and the count of every thread (give or take a batch each).
  std::string messages[2];
  auto work = [&](int k) {
    const RhsBudget::Shared::Task task(shared);
    try {
      for (int i = 0; i < 900; ++i) (void)sys.rate(0.0, some_state());
    } catch (const budget_exceeded& e) {
      messages[k] = e.what();
    }
  };
  std::thread t(work, 1);
  work(0);
  t.join();
  const std::string m = messages[0].empty() ? messages[1] : messages[0];
  ASSERT_FALSE(m.empty()) << "1800 evaluations against a limit of 1000: nobody stopped";
  EXPECT_NE(m.find("simulation.max_rhs_evaluations: the shared job stopped after"), std::string::npos) << m;
  EXPECT_LE(shared.used(), 1000u + 2u * 64u);
}

TEST(RhsBudget, AJobNestedInATaskChargesThatTasksSharedCount) {
  const ForcedSystem sys = paper_system();
  const RhsBudget b(100.0, "simulation.max_rhs_evaluations", "the outer job");
  const std::uint64_t before = rhs_evaluations();
  {
    const RhsBudget::Shared outer;
    std::thread t([&] {
      const RhsBudget::Shared::Task task(outer);
      const RhsBudget::Shared inner;  // a job inside the task (the segments of one start)
      std::thread u([&] {
        const RhsBudget::Shared::Task leaf(inner);
        for (int i = 0; i < 30; ++i) (void)sys.rate(0.0, some_state());
      });
      u.join();
      EXPECT_EQ(inner.used(), 30u);
    });
    t.join();
    EXPECT_EQ(outer.used(), 30u);  // the nested work reached the outer count
    // The outer budget has 70 left: the next 70 go, and the one after stops.
    const RhsBudget::Shared::Task task(outer);
    EXPECT_THROW(
        {
          for (int i = 0; i < 200; ++i) (void)sys.rate(0.0, some_state());
        },
        budget_exceeded);
  }
  EXPECT_GE(rhs_evaluations() - before, 100u);
}

TEST(RhsBudget, ALimitThatIsNotANumberOfEvaluationsIsRefused) {
  for (const double bad : {0.0, 0.5, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(RhsBudget(bad, "simulation.max_rhs_evaluations", "x"), std::invalid_argument) << bad;
  }
  EXPECT_NO_THROW(RhsBudget(1e30, "simulation.max_rhs_evaluations", "x"));  // beyond the counter: no limit of its own
}

}  // namespace
}  // namespace sailcone::periodic
