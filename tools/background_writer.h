// Writes files on worker threads while the caller goes on (a render encodes frame N's PNG while
// frame N+1 renders). At most `capacity` jobs are waiting or running at once, so the memory held
// by frames in flight stays bounded whatever the encoder's speed. Jobs write files of their own,
// so the order they finish in does not matter and the bytes are what one thread would write.
#pragma once
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace crowd::tools {

class BackgroundWriter {
 public:
  // `workers` ≥ 1 threads; `capacity` ≥ workers jobs in flight.
  BackgroundWriter(unsigned workers, std::size_t capacity);
  // Jobs not yet started are dropped; running ones are waited for (they write into staging that
  // the caller removes after this).
  ~BackgroundWriter();
  BackgroundWriter(const BackgroundWriter&) = delete;
  BackgroundWriter& operator=(const BackgroundWriter&) = delete;

  // Queues a job, blocking while `capacity` are in flight. The first job that threw stops the
  // rest (they are dropped) and its exception is rethrown here or by finish().
  void submit(std::function<void()> job);
  // Waits for every job; rethrows the first failure.
  void finish();

  // One worker per core beyond the one that renders, at least one: on two cores, one encoder
  // beside the renderer's thread pool.
  static unsigned default_workers();

 private:
  void work();
  void rethrow_failure();  // with mutex_ held

  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> queue_;
  std::size_t in_flight_ = 0;  // queued or running
  bool stopping_ = false;
  std::exception_ptr failure_;
  std::vector<std::thread> threads_;
};

}  // namespace crowd::tools
