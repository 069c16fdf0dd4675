#pragma once
/// The one way scout runs work on several threads (the experiment runner, the
/// oracle, the dataset builder, the rollout evaluator, the H4 sweeps, the
/// Python vector environment).
///
/// Exception-safe: every thread started is joined on every way out, and the
/// first exception a worker throws is rethrown on the calling thread once all
/// have stopped. A thread that cannot be started (std::system_error: too many
/// threads, no memory) never terminates the process: the pool runs with the
/// threads it got, down to none. Callers hand work out by index (a shared
/// counter), so which worker runs an item never changes its result.

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace scout {

/// Starts one thread running `body`; throws std::system_error when it cannot.
/// Tests pass one that fails on purpose.
using ThreadStarter = std::function<std::thread(std::function<void()> body)>;

/// Threads running work(1) .. work(started()) in the background, joined by
/// join() or the destructor.
class BackgroundWorkers {
 public:
  /// Tries to start `threads` threads; the worker numbers are 1 .. started().
  /// An exception thrown by a worker is kept for join().
  BackgroundWorkers(std::size_t threads, std::function<void(std::size_t worker)> work,
                    const ThreadStarter& start = {});
  ~BackgroundWorkers();
  BackgroundWorkers(const BackgroundWorkers&) = delete;
  BackgroundWorkers& operator=(const BackgroundWorkers&) = delete;

  /// Threads that did start (the rest failed to start).
  [[nodiscard]] std::size_t started() const noexcept { return threads_.size(); }
  /// Waits for every thread, then rethrows the first exception a worker threw.
  void join();
  /// Keeps `error` if it is the first (workers and the calling thread alike).
  void keepError(std::exception_ptr error);

 private:
  void joinAll() noexcept;

  std::function<void(std::size_t)> work_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::exception_ptr error_;
};

/// Runs work(0) on the calling thread and work(1) .. work(threads - 1) on new
/// threads (fewer when a start fails), waits for all, and rethrows the first
/// exception. Returns how many workers ran, 1 .. max(threads, 1).
std::size_t runWorkers(std::size_t threads, const std::function<void(std::size_t worker)>& work,
                       const ThreadStarter& start = {});

/// Calls body(worker, i) once for every i in [0, n) on up to `threads` workers
/// (worker < threads); after the first exception no new index starts, and the
/// exception is rethrown once every worker has stopped.
void parallelFor(std::size_t n, std::size_t threads,
                 const std::function<void(std::size_t worker, std::size_t i)>& body,
                 const ThreadStarter& start = {});

/// Threads kept alive between batches, for a caller that hands out many small
/// batches (the Python vector environment steps every environment once per
/// call, where starting threads each time would cost more than the step).
/// run(n, body) calls body(i) once for every i in [0, n) on the kept threads
/// and the calling thread, waits for all, and rethrows the exception of the
/// lowest index that threw (the same one whatever the thread count).
class PersistentWorkers {
 public:
  /// `threads` counts the calling thread: threads - 1 helpers are started
  /// (fewer when a start fails; with none, run() works alone).
  explicit PersistentWorkers(std::size_t threads, const ThreadStarter& start = {});
  ~PersistentWorkers();
  PersistentWorkers(const PersistentWorkers&) = delete;
  PersistentWorkers& operator=(const PersistentWorkers&) = delete;

  /// The calling thread plus the helpers that started.
  [[nodiscard]] std::size_t threads() const noexcept { return helpers_.size() + 1; }
  /// Not reentrant: one batch at a time, from one thread.
  void run(std::size_t n, const std::function<void(std::size_t i)>& body);

 private:
  void helperLoop();
  void takeIndices();  // runs indices of the current batch until none is left
  void stopAndJoin() noexcept;

  std::vector<std::thread> helpers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(std::size_t)>* body_ = nullptr;
  std::vector<std::exception_ptr> errors_;  // by index
  std::size_t next_ = 0;
  std::size_t count_ = 0;
  std::size_t remaining_ = 0;
  std::uint64_t batch_ = 0;
  bool stop_ = false;
};

}  // namespace scout
