// Work split over all cores with std::thread. Work is cut into chunks whose results depend only on
// the chunk index (never on the thread count), so seeded results are the same on any machine.
#pragma once

#include <functional>

namespace wsd {

// Threads used by ParallelFor: WSD_THREADS if set (an integer 1 ... kMaxWorkerThreads, read by
// core/parse.h; anything else is an InputError naming the variable, exit 2), else
// std::thread::hardware_concurrency().
constexpr int kMaxWorkerThreads = 1024;
int WorkerCount();

// Calls body(chunk, worker) for chunk in [0, chunks), each exactly once, spread over
// min(WorkerCount(), chunks) threads; worker in [0, WorkerCount()) identifies the thread (one id
// per thread), for per-thread scratch space. Which chunks a worker runs depends on scheduling, so a
// per-worker floating-point sum is not reproducible: keep partial results per chunk and combine
// them in chunk order (or sum exactly, in integers). Rethrows the first exception; chunks not yet
// started then do not run. The calling thread checks for an interrupt (core/interrupt.h) after each
// chunk it runs.
void ParallelFor(long long chunks, const std::function<void(long long chunk, int worker)>& body);

}  // namespace wsd
