#include "scout/core/worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

namespace scout {
namespace {

// Starts threads normally until `allowed` have started, then fails as
// std::thread does when the system has no more threads to give.
ThreadStarter failingAfter(int allowed) {
  auto count = std::make_shared<std::atomic<int>>(0);
  return [count, allowed](std::function<void()> body) {
    if ((*count)++ >= allowed) {
      throw std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again));
    }
    return std::thread(std::move(body));
  };
}

// Each index squared, written by whichever worker got it.
std::vector<std::size_t> squares(std::size_t n, std::size_t threads, const ThreadStarter& start,
                                 std::set<std::size_t>* workers = nullptr) {
  std::vector<std::size_t> out(n, 0);
  std::mutex mutex;
  parallelFor(
      n, threads,
      [&](std::size_t worker, std::size_t i) {
        out[i] = i * i;
        if (workers != nullptr) {
          const std::lock_guard lock(mutex);
          workers->insert(worker);
        }
      },
      start);
  return out;
}

TEST(WorkerPoolTest, EveryIndexOnceWhateverTheThreadCount) {
  const std::vector<std::size_t> one = squares(1000, 1, {});
  for (std::size_t i = 0; i < one.size(); ++i) ASSERT_EQ(one[i], i * i);
  for (const std::size_t threads : {2u, 3u, 8u}) {
    std::set<std::size_t> workers;
    EXPECT_EQ(squares(1000, threads, {}, &workers), one) << threads << " threads";
    for (const std::size_t w : workers) EXPECT_LT(w, threads);
  }
  EXPECT_TRUE(squares(0, 4, {}).empty());
}

TEST(WorkerPoolTest, FailingThreadStartsFallBackToFewerThreads) {
  const std::vector<std::size_t> expected = squares(500, 1, {});
  for (const int allowed : {0, 1, 2}) {
    std::set<std::size_t> workers;
    EXPECT_EQ(squares(500, 4, failingAfter(allowed), &workers), expected) << allowed;
    for (const std::size_t w : workers) EXPECT_LE(w, static_cast<std::size_t>(allowed));
  }
  // runWorkers says how many ran: the calling thread plus those that started.
  EXPECT_EQ(runWorkers(
                4, [](std::size_t) {}, failingAfter(0)),
            1u);
  EXPECT_EQ(runWorkers(
                4, [](std::size_t) {}, failingAfter(2)),
            3u);
  EXPECT_EQ(runWorkers(4, [](std::size_t) {}), 4u);
  BackgroundWorkers none(
      3, [](std::size_t) {}, failingAfter(0));
  EXPECT_EQ(none.started(), 0u);
  EXPECT_NO_THROW(none.join());
}

TEST(WorkerPoolTest, FirstExceptionIsRethrownAfterEveryWorkerStopped) {
  std::atomic<int> running{0};
  std::atomic<int> seen_after{0};
  try {
    parallelFor(10000, 4, [&](std::size_t, std::size_t i) {
      ++running;
      if (i == 17) throw std::runtime_error("item 17");
      --running;
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "item 17");
    seen_after = running.load();
  }
  EXPECT_EQ(seen_after, 1);  // only the thrower never finished: the others had stopped
  // A background worker's exception comes out of join().
  BackgroundWorkers pool(2, [](std::size_t w) {
    if (w == 2) throw std::logic_error("worker 2");
  });
  EXPECT_EQ(pool.started(), 2u);
  EXPECT_THROW(pool.join(), std::logic_error);
}

TEST(PersistentWorkersTest, EveryIndexOnceInEveryBatchWhateverTheThreads) {
  for (const int allowed : {0, 1, 3}) {
    PersistentWorkers pool(4, failingAfter(allowed));
    EXPECT_EQ(pool.threads(), static_cast<std::size_t>(allowed) + 1);
    for (std::size_t batch = 0; batch < 50; ++batch) {
      const std::size_t n = batch % 7;  // also empty and single-item batches
      std::vector<std::atomic<int>> calls(n);
      pool.run(n, [&](std::size_t i) { ++calls[i]; });
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(calls[i].load(), 1) << batch << ", " << i;
    }
  }
}

TEST(PersistentWorkersTest, TheLowestFailingIndexIsRethrownAndThePoolGoesOn) {
  PersistentWorkers pool(3);
  for (int round = 0; round < 20; ++round) {
    std::atomic<int> done{0};
    try {
      pool.run(40, [&](std::size_t i) {
        if (i == 29 || i == 11) throw std::runtime_error("item " + std::to_string(i));
        ++done;
      });
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "item 11");
    }
    EXPECT_EQ(done.load(), 38);  // every other index still ran
  }
  std::atomic<int> after{0};
  pool.run(5, [&](std::size_t) { ++after; });
  EXPECT_EQ(after.load(), 5);
}

}  // namespace
}  // namespace scout
