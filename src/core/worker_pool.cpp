#include "scout/core/worker_pool.hpp"

#include <algorithm>
#include <atomic>
#include <system_error>
#include <utility>

namespace scout {

BackgroundWorkers::BackgroundWorkers(std::size_t threads,
                                     std::function<void(std::size_t worker)> work,
                                     const ThreadStarter& start)
    : work_(std::move(work)) {
  try {
    threads_.reserve(threads);
    for (std::size_t w = 1; w <= threads; ++w) {
      std::function<void()> body = [this, w] {
        try {
          work_(w);
        } catch (...) {
          keepError(std::current_exception());
        }
      };
      try {
        threads_.push_back(start ? start(std::move(body)) : std::thread(std::move(body)));
      } catch (const std::system_error&) {
        break;  // fewer threads: the work goes to those that started
      }
    }
  } catch (...) {
    joinAll();  // out of memory: no thread may outlive the pool
    throw;
  }
}

BackgroundWorkers::~BackgroundWorkers() { joinAll(); }

void BackgroundWorkers::joinAll() noexcept {
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
}

void BackgroundWorkers::join() {
  joinAll();
  const std::lock_guard lock(mutex_);
  if (error_) std::rethrow_exception(error_);
}

void BackgroundWorkers::keepError(std::exception_ptr error) {
  const std::lock_guard lock(mutex_);
  if (!error_) error_ = std::move(error);
}

std::size_t runWorkers(std::size_t threads, const std::function<void(std::size_t worker)>& work,
                       const ThreadStarter& start) {
  BackgroundWorkers helpers(threads > 1 ? threads - 1 : 0, work, start);
  try {
    work(0);
  } catch (...) {
    helpers.keepError(std::current_exception());
  }
  helpers.join();
  return helpers.started() + 1;
}

void parallelFor(std::size_t n, std::size_t threads,
                 const std::function<void(std::size_t worker, std::size_t i)>& body,
                 const ThreadStarter& start) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  runWorkers(
      std::min(n, threads),
      [&](std::size_t worker) {
        try {
          for (std::size_t i = next++; i < n && !failed; i = next++) body(worker, i);
        } catch (...) {
          failed = true;
          throw;
        }
      },
      start);
}

}  // namespace scout
