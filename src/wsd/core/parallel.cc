#include "wsd/core/parallel.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace wsd {

int WorkerCount() {
  if (const char* text = std::getenv("WSD_THREADS")) {
    const int requested = std::atoi(text);
    if (requested > 0) return requested;
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

void ParallelFor(long long chunks, const std::function<void(long long, int)>& body) {
  const int workers = static_cast<int>(std::min<long long>(WorkerCount(), std::max(1LL, chunks)));
  std::atomic<long long> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto run = [&](int worker) {
    for (long long chunk; (chunk = next.fetch_add(1)) < chunks;) {
      try {
        body(chunk, worker);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = chunks;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int worker = 1; worker < workers; ++worker) threads.emplace_back(run, worker);
  run(0);
  for (auto& thread : threads) thread.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace wsd
