// ParallelFor's contract (parallel.h): every chunk runs exactly once, worker ids lie in
// [0, WorkerCount()), the first exception reaches the caller; WorkerCount follows WSD_THREADS.
#include "wsd/core/parallel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "wsd/core/errors.h"

namespace wsd {
namespace {

// Sets WSD_THREADS for one test and restores it afterwards.
class ThreadCount {
 public:
  explicit ThreadCount(int threads) {
    if (const char* previous = std::getenv("WSD_THREADS")) saved_ = previous, had_ = true;
    setenv("WSD_THREADS", std::to_string(threads).c_str(), 1);
  }
  ~ThreadCount() { had_ ? setenv("WSD_THREADS", saved_.c_str(), 1) : unsetenv("WSD_THREADS"); }

 private:
  std::string saved_;
  bool had_ = false;
};

TEST(ParallelTest, WorkerCountFollowsWsdThreads) {
  {
    const ThreadCount threads(3);
    EXPECT_EQ(WorkerCount(), 3);
  }
  {
    const ThreadCount at_the_bound(kMaxWorkerThreads);
    EXPECT_EQ(WorkerCount(), kMaxWorkerThreads);
  }
  // Not an integer 1 ... kMaxWorkerThreads (read by core/parse.h): bad input naming the variable.
  for (const char* text : {"0", "-2", "abc", "3x", " 3", "1025", "99999999999999999999", ""}) {
    setenv("WSD_THREADS", text, 1);
    try {
      WorkerCount();
      ADD_FAILURE() << "WSD_THREADS=" << text << " accepted";
    } catch (const InputError& error) {
      EXPECT_EQ(error.source(), "environment");
      EXPECT_EQ(error.key(), "WSD_THREADS");
    }
  }
  unsetenv("WSD_THREADS");
  EXPECT_EQ(WorkerCount(), static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
}

TEST(ParallelTest, EveryChunkRunsExactlyOnceOnAWorkerInRange) {
  for (int threads : {1, 2, 4, 7}) {
    const ThreadCount count(threads);
    for (long long chunks : {0LL, 1LL, 3LL, 1000LL}) {
      std::vector<std::atomic<int>> runs(chunks);
      std::atomic<int> out_of_range{0};
      std::mutex mutex;
      std::set<std::pair<std::thread::id, int>> pairs;
      ParallelFor(chunks, [&](long long chunk, int worker) {
        ++runs[chunk];
        if (worker < 0 || worker >= threads) ++out_of_range;
        std::lock_guard<std::mutex> lock(mutex);
        pairs.insert({std::this_thread::get_id(), worker});
      });
      for (long long chunk = 0; chunk < chunks; ++chunk)
        EXPECT_EQ(runs[chunk], 1) << threads << " threads, chunk " << chunk;
      EXPECT_EQ(out_of_range, 0) << threads << " threads";
      // One worker id per thread and one thread per worker id, so per-worker accumulators never race.
      std::set<std::thread::id> seen_threads;
      std::set<int> seen_workers;
      for (const auto& [thread, worker] : pairs) {
        EXPECT_TRUE(seen_threads.insert(thread).second) << "a thread with two worker ids";
        EXPECT_TRUE(seen_workers.insert(worker).second) << "worker id " << worker << " on two threads";
      }
      EXPECT_LE(static_cast<long long>(seen_workers.size()), std::max(1LL, std::min<long long>(threads, chunks)));
    }
  }
}

TEST(ParallelTest, TheFirstExceptionReachesTheCallerAndStopsTheLoop) {
  for (int threads : {1, 2, 4}) {
    const ThreadCount count(threads);
    std::atomic<long long> ran{0};
    try {
      ParallelFor(100000, [&](long long chunk, int) {
        ++ran;
        if (chunk == 10) throw std::runtime_error("chunk 10 failed");
      });
      ADD_FAILURE() << "the exception was swallowed (" << threads << " threads)";
    } catch (const std::runtime_error& error) {
      EXPECT_STREQ(error.what(), "chunk 10 failed");
    }
    EXPECT_LT(ran.load(), 100000) << "chunks handed out after the failure";
  }
}

}  // namespace
}  // namespace wsd
