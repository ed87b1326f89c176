#include "wsd/core/interrupt.h"

#include <atomic>
#include <chrono>

namespace wsd {
namespace {
std::atomic<bool (*)()> installed{nullptr};
std::atomic<long long> last_check_ns{0};
constexpr long long kCheckIntervalNs = 50'000'000;
}  // namespace

void SetInterruptCheck(bool (*check)()) { installed = check; }

void CheckInterrupt() {
  bool (*check)() = installed.load(std::memory_order_relaxed);
  if (!check) return;
  const long long now =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
  if (now - last_check_ns.load(std::memory_order_relaxed) < kCheckIntervalNs) return;
  last_check_ns = now;
  if (check()) throw Interrupted();
}

}  // namespace wsd
