// BackgroundWriter: every job runs, at most `capacity` are in flight, the first failure stops the
// rest and reaches the caller, and destruction drops what has not started.
#include "tools/background_writer.h"

#include <atomic>
#include <chrono>
#include <future>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

namespace crowd::tools {
namespace {

using namespace std::chrono_literals;

TEST(BackgroundWriter, RunsEveryJob) {
  std::atomic<int> sum{0};
  BackgroundWriter writer(2, 3);
  for (int i = 1; i <= 100; ++i) writer.submit([&sum, i] { sum += i; });
  writer.finish();
  EXPECT_EQ(sum.load(), 5050);
}

TEST(BackgroundWriter, SubmitBlocksAtCapacity) {
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<int> started{0};
  BackgroundWriter writer(1, 2);
  // One running (held), one queued: the writer is full.
  writer.submit([&] { ++started; released.wait(); });
  writer.submit([&] { ++started; });
  std::atomic<bool> third_accepted{false};
  std::thread producer([&] {
    writer.submit([&] { ++started; });
    third_accepted = true;
  });
  std::this_thread::sleep_for(100ms);
  EXPECT_FALSE(third_accepted.load()) << "a third job was accepted while two were in flight";
  release.set_value();
  producer.join();
  EXPECT_TRUE(third_accepted.load());
  writer.finish();
  EXPECT_EQ(started.load(), 3);
}

TEST(BackgroundWriter, FirstFailureStopsTheRestAndIsRethrown) {
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<int> ran{0};
  BackgroundWriter writer(1, 4);
  writer.submit([&] {
    released.wait();
    throw std::runtime_error("disk full");
  });
  writer.submit([&] { ++ran; });
  writer.submit([&] { ++ran; });
  release.set_value();
  try {
    writer.finish();
    FAIL() << "finish() did not rethrow the job's failure";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "disk full");
  }
  EXPECT_EQ(ran.load(), 0) << "jobs queued behind a failure still ran";
  EXPECT_THROW(writer.submit([] {}), std::runtime_error) << "submit() after a failure must rethrow it";
}

TEST(BackgroundWriter, DestructionDropsJobsNotStarted) {
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<int> ran{0};
  std::thread releaser;
  {
    BackgroundWriter writer(1, 8);
    writer.submit([&] { released.wait(); ++ran; });
    std::this_thread::sleep_for(50ms);  // the first job is running
    for (int i = 0; i < 5; ++i) writer.submit([&] { ++ran; });
    releaser = std::thread([&] {
      std::this_thread::sleep_for(50ms);
      release.set_value();
    });
  }  // waits for the running job only
  releaser.join();
  EXPECT_EQ(ran.load(), 1);
}

TEST(BackgroundWriter, RefusesNoWorkersOrTooSmallACapacity) {
  EXPECT_THROW(BackgroundWriter(0, 1), std::invalid_argument);
  EXPECT_THROW(BackgroundWriter(2, 1), std::invalid_argument);
  EXPECT_NO_THROW(BackgroundWriter(2, 2));
}

}  // namespace
}  // namespace crowd::tools
