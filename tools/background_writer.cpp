#include "tools/background_writer.h"

#include <algorithm>
#include <stdexcept>

namespace crowd::tools {

BackgroundWriter::BackgroundWriter(unsigned workers, std::size_t capacity) : capacity_(capacity) {
  if (workers == 0 || capacity < workers) throw std::invalid_argument("BackgroundWriter: needs workers >= 1 and capacity >= workers");
  threads_.reserve(workers);
  try {
    for (unsigned i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
  } catch (...) {  // a thread that would not start: stop those that did before giving up
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    changed_.notify_all();
    for (auto& thread : threads_) thread.join();
    throw;
  }
}

BackgroundWriter::~BackgroundWriter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    in_flight_ -= queue_.size();
    queue_.clear();
  }
  changed_.notify_all();
  for (auto& thread : threads_) thread.join();
}

unsigned BackgroundWriter::default_workers() {
  const unsigned cores = std::thread::hardware_concurrency();
  return std::max(1u, cores > 1 ? cores - 1 : 1u);
}

void BackgroundWriter::rethrow_failure() {
  if (failure_) std::rethrow_exception(failure_);
}

void BackgroundWriter::submit(std::function<void()> job) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return in_flight_ < capacity_ || failure_; });
  rethrow_failure();
  queue_.push_back(std::move(job));
  ++in_flight_;
  lock.unlock();
  changed_.notify_all();
}

void BackgroundWriter::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return in_flight_ == 0; });
  rethrow_failure();
}

void BackgroundWriter::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping, nothing left to start
    auto job = std::move(queue_.front());
    queue_.pop_front();
    if (failure_) {  // an earlier job failed: the rest are not worth writing
      --in_flight_;
      changed_.notify_all();
      continue;
    }
    lock.unlock();
    std::exception_ptr thrown;
    try {
      job();
    } catch (...) {
      thrown = std::current_exception();
    }
    lock.lock();
    if (thrown && !failure_) failure_ = thrown;
    --in_flight_;
    changed_.notify_all();
  }
}

}  // namespace crowd::tools
