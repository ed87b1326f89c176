// Work split over all cores with std::thread. Work is cut into chunks whose results depend only on
// the chunk index (never on the thread count), so seeded results are the same on any machine.
#pragma once

#include <functional>

namespace wsd {

// Threads used by ParallelFor: WSD_THREADS if set, else std::thread::hardware_concurrency().
int WorkerCount();

// Calls body(chunk, worker) for chunk in [0, chunks), spread over WorkerCount() threads; worker in
// [0, WorkerCount()) identifies the thread, for per-thread accumulators. Rethrows the first exception.
void ParallelFor(long long chunks, const std::function<void(long long chunk, int worker)>& body);

}  // namespace wsd
