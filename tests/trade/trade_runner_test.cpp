// Runner (trade/trade_runner): the same bytes whatever the thread count, chunk size,
// starting point or number of processes (an in-process transport stands in for MPI).
#include "sailcone/trade/trade_runner.hpp"

#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "sailcone/output/trade_output.hpp"
#include "trade/trade_fixture.hpp"

namespace sailcone::trade {
namespace {

std::string run_all(const TradeSpec& spec, unsigned threads, std::size_t chunk, std::size_t first = 0) {
  std::string out;
  std::size_t expect = first;
  RunOptions o;
  o.threads = threads;
  o.chunk_points = chunk;
  o.first_index = first;
  const std::size_t n = run_trade(
      spec, o, [](const DesignPointResult& r) { return output::trade_record(r); },
      [&](std::size_t lo, std::size_t hi, const std::string& text) {
        EXPECT_EQ(lo, expect);  // strictly in index order
        expect = hi;
        out += text;
      });
  EXPECT_EQ(n, point_count(spec) - first);
  return out;
}

TEST(TradeRunner, SameOutputWhateverTheThreadsAndChunks) {
  const config::TradeConfig tc = test::small_trade(9, 7);
  const std::string one = run_all(tc.spec, 1, 32);
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 63);
  EXPECT_EQ(run_all(tc.spec, 2, 32), one);
  EXPECT_EQ(run_all(tc.spec, 3, 1), one);
  EXPECT_EQ(run_all(tc.spec, 4, 5), one);
}

TEST(TradeRunner, SlowPointsAreJournalledOneByOne) {
  // Issue 32 item 4: a season trade's points were journalled in chunks of 32, so a kill lost
  // every finished point and 12 points were one chunk (one thread). A study with a season or a
  // robust gain hands the sink one point at a time, in order; closed-form studies keep 32.
  config::TradeConfig tc = test::small_trade(3, 2);
  EXPECT_EQ(chunk_points_for(tc.spec), 32u);
  tc.spec.robust.emplace();
  EXPECT_EQ(chunk_points_for(tc.spec), 1u);
  tc.spec.robust.reset();
  tc.spec.season.emplace();
  EXPECT_EQ(chunk_points_for(tc.spec), 1u);
  // One sink call per point, each as soon as those before it are in.
  config::TradeConfig plain = test::small_trade(3, 2);
  RunOptions o;
  o.threads = 2;
  o.chunk_points = chunk_points_for(tc.spec);
  std::size_t calls = 0;
  (void)run_trade(
      plain.spec, o, [](const DesignPointResult& r) { return output::trade_record(r); },
      [&](std::size_t lo, std::size_t hi, const std::string&) {
        EXPECT_EQ(hi, lo + 1);
        ++calls;
      });
  EXPECT_EQ(calls, point_count(plain.spec));
}

TEST(TradeRunner, StartingPartWayGivesTheRest) {
  const config::TradeConfig tc = test::small_trade(9, 7);
  const std::string all = run_all(tc.spec, 2, 4);
  std::size_t pos = 0;
  for (int i = 0; i < 20; ++i) pos = all.find('\n', pos) + 1;
  EXPECT_EQ(run_all(tc.spec, 2, 4, 20), all.substr(pos));
}

/// Ranks in one process, for the test: chunks go through a locked queue.
class QueueTransport : public Transport {
 public:
  QueueTransport(std::size_t rank, std::size_t ranks, std::deque<std::pair<std::size_t, std::string>>& q, std::mutex& m)
      : rank_(rank), ranks_(ranks), q_(q), m_(m) {}
  [[nodiscard]] std::size_t rank() const override { return rank_; }
  [[nodiscard]] std::size_t ranks() const override { return ranks_; }
  void send(std::size_t chunk, const std::string& text) override {
    const std::lock_guard l(m_);
    q_.emplace_back(chunk, text);
  }
  std::optional<std::pair<std::size_t, std::string>> poll() override {
    const std::lock_guard l(m_);
    if (q_.empty()) return std::nullopt;
    auto v = std::move(q_.front());
    q_.pop_front();
    return v;
  }

 private:
  std::size_t rank_, ranks_;
  std::deque<std::pair<std::size_t, std::string>>& q_;
  std::mutex& m_;
};

TEST(TradeRunner, ThreeRanksGiveTheOneProcessOutput) {
  const config::TradeConfig tc = test::small_trade(9, 7);
  const std::string one = run_all(tc.spec, 1, 32);
  std::deque<std::pair<std::size_t, std::string>> q;
  std::mutex m;
  RunOptions o;
  o.threads = 1;
  o.chunk_points = 3;
  const Formatter f = [](const DesignPointResult& r) { return output::trade_record(r); };
  std::vector<std::thread> others;
  std::vector<std::size_t> counts(3, 0);
  for (std::size_t r = 1; r < 3; ++r) {
    others.emplace_back([&, r] {
      QueueTransport t(r, 3, q, m);
      counts[r] = run_trade(tc.spec, o, f, {}, &t);
    });
  }
  QueueTransport root(0, 3, q, m);
  std::string out;
  counts[0] = run_trade(
      tc.spec, o, f, [&](std::size_t, std::size_t, const std::string& t) { out += t; }, &root);
  for (auto& t : others) t.join();
  EXPECT_EQ(out, one);
  EXPECT_EQ(counts[0] + counts[1] + counts[2], 63u);
  EXPECT_GT(counts[1], 0u);
  EXPECT_GT(counts[2], 0u);
}

TEST(TradeRunner, AFailingPointStopsTheRunWithItsError) {
  const config::TradeConfig tc = test::small_trade(9, 7);
  RunOptions o;
  o.threads = 2;
  EXPECT_THROW(run_trade(
                   tc.spec, o,
                   [](const DesignPointResult& r) -> std::string {
                     if (r.point.index == 40) throw std::runtime_error("boom");
                     return "x\n";
                   },
                   [](std::size_t, std::size_t, const std::string&) {}),
               std::runtime_error);
}

}  // namespace
}  // namespace sailcone::trade
