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

PersistentWorkers::PersistentWorkers(std::size_t threads, const ThreadStarter& start) {
  try {
    const std::size_t helpers = threads > 1 ? threads - 1 : 0;
    helpers_.reserve(helpers);
    for (std::size_t h = 0; h < helpers; ++h) {
      std::function<void()> body = [this] { helperLoop(); };
      try {
        helpers_.push_back(start ? start(std::move(body)) : std::thread(std::move(body)));
      } catch (const std::system_error&) {
        break;  // fewer helpers: the calling thread and those that started do the work
      }
    }
  } catch (...) {
    stopAndJoin();  // out of memory: no thread may outlive the pool
    throw;
  }
}

PersistentWorkers::~PersistentWorkers() { stopAndJoin(); }

void PersistentWorkers::stopAndJoin() noexcept {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : helpers_) {
    if (t.joinable()) t.join();
  }
}

void PersistentWorkers::takeIndices() {
  for (;;) {
    std::size_t i = 0;
    {
      const std::lock_guard lock(mutex_);
      if (next_ >= count_) return;
      i = next_++;
    }
    try {
      (*body_)(i);
    } catch (...) {
      errors_[i] = std::current_exception();  // each index is written by one thread
    }
    const std::lock_guard lock(mutex_);
    if (--remaining_ == 0) done_.notify_all();
  }
}

void PersistentWorkers::helperLoop() {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || batch_ != seen; });
      if (stop_) return;
      seen = batch_;
    }
    takeIndices();
  }
}

void PersistentWorkers::run(std::size_t n, const std::function<void(std::size_t i)>& body) {
  if (n == 0) return;
  errors_.assign(n, nullptr);
  {
    const std::lock_guard lock(mutex_);
    body_ = &body;
    next_ = 0;
    count_ = n;
    remaining_ = n;
    ++batch_;
  }
  wake_.notify_all();
  takeIndices();
  {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return remaining_ == 0; });
    body_ = nullptr;
  }
  for (const std::exception_ptr& e : errors_) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace scout
