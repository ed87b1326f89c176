#include "wsd/core/parallel.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "wsd/core/errors.h"
#include "wsd/core/interrupt.h"
#include "wsd/core/parse.h"

namespace wsd {

int WorkerCount() {
  if (const char* text = std::getenv("WSD_THREADS")) {
    const ParsedInteger parsed = ParseInteger(text);
    if (!parsed.value || *parsed.value < 1 || *parsed.value > kMaxWorkerThreads)
      throw InputError("environment", "WSD_THREADS", text,
                       parsed.value ? "must be from 1 to " + std::to_string(kMaxWorkerThreads) : parsed.problem);
    return static_cast<int>(*parsed.value);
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
        if (worker == 0) CheckInterrupt();  // the calling thread: the host's Ctrl-C, between chunks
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
