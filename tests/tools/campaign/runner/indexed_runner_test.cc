// Tests for tools/campaign/runner/indexed_runner.cc (also the ThreadSanitizer check of the runner:
// build with -DMEND_SANITIZE=thread and run this binary).
#include "tools/campaign/runner/indexed_runner.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <thread>
#include <vector>

namespace mend::campaign {
namespace {

// a result that depends on the index only, with some work in it
std::uint64_t Work(int index) {
  std::uint64_t x = static_cast<std::uint64_t>(index) * 0x9E3779B97F4A7C15ull + 1;
  for (int k = 0; k < 1000; ++k) x ^= x << 13, x ^= x >> 7, x ^= x << 17;
  return x;
}

TEST(IndexedRunnerTest, RunsEveryIndexOnceWhateverTheJobs) {
  constexpr int kCount = 500;
  std::vector<std::uint64_t> expected(kCount);
  for (int i = 0; i < kCount; ++i) expected[i] = Work(i);
  for (int jobs : {1, 2, 3, 8}) {
    std::vector<std::atomic<int>> runs(kCount);
    std::vector<std::uint64_t> results(kCount, 0);
    RunIndexed(kCount, jobs, [&](int i) {
      ++runs[i];
      results[i] = Work(i);
    });
    for (int i = 0; i < kCount; ++i) ASSERT_EQ(runs[i].load(), 1) << "index " << i;
    EXPECT_EQ(results, expected) << "--jobs " << jobs;
  }
}

TEST(IndexedRunnerTest, NoItemsRunsNothing) {
  std::atomic<int> runs{0};
  RunIndexed(0, 4, [&](int) { ++runs; });
  EXPECT_EQ(runs.load(), 0);
}

TEST(IndexedRunnerTest, NoNewItemStartsOnceStopIsSet) {
  for (int jobs : {1, 4}) {
    std::atomic<bool> stop{false};
    std::atomic<int> runs{0};
    RunIndexed(
        1000, jobs,
        [&](int i) {
          ++runs;
          if (i == 10) stop = true;
          // an item after 10 holds its worker until the flag is up, so that no worker can
          // take a second one before it
          while (i > 10 && !stop) std::this_thread::yield();
        },
        &stop);
    // items 0..10 all run; then at most one item in flight on each other worker
    EXPECT_GE(runs.load(), 11) << "--jobs " << jobs;
    EXPECT_LE(runs.load(), 11 + jobs - 1) << "--jobs " << jobs;
  }
}

TEST(IndexedRunnerTest, AnEscapingExceptionIsRethrownAfterTheWorkersStop) {
  for (int jobs : {1, 4}) {
    std::atomic<int> running{0};
    std::atomic<int> runs{0};
    EXPECT_THROW(RunIndexed(1000, jobs,
                            [&](int i) {
                              ++running;
                              ++runs;
                              const bool fail = i == 5;
                              --running;
                              if (fail) throw std::runtime_error("item 5");
                            }),
                 std::runtime_error);
    EXPECT_EQ(running.load(), 0) << "a worker still ran when the exception came back";
    if (jobs == 1) EXPECT_EQ(runs.load(), 6);
  }
}

TEST(IndexedRunnerTest, ClampJobsStaysWithinOneAndTheItemsAndMaxJobs) {
  EXPECT_EQ(ClampJobs(1, 10), 1);
  EXPECT_EQ(ClampJobs(2, 10), 2);
  EXPECT_EQ(ClampJobs(1000, 3), 3);
  EXPECT_EQ(ClampJobs(1000, 0), 1);
  EXPECT_EQ(ClampJobs(1000, 1 << 20), MaxJobs());
  EXPECT_GE(ClampJobs(0, 1 << 20), 1);  // 0 or less: the hardware thread count
  EXPECT_GE(ClampJobs(-3, 1 << 20), 1);
  EXPECT_GE(MaxJobs(), 2);
}

}  // namespace
}  // namespace mend::campaign
