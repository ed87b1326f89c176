#include "wsd/harness/progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace wsd {
namespace {

std::string Duration(double seconds) {
  char text[32];
  const long long s = static_cast<long long>(seconds + 0.5);
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%lldh%02lldm", s / 3600, s / 60 % 60);
  else if (s >= 60)
    std::snprintf(text, sizeof text, "%lldm%02llds", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%llds", s);
  return text;
}

}  // namespace

Progress::Progress(std::vector<RunWork> work, std::string label)
    : total_(static_cast<long long>(work.size())),
      work_(std::move(work)),
      label_(std::move(label)),
      terminal_(::isatty(STDERR_FILENO) == 1) {
  for (const RunWork& run : work_) families_[run.family].operations_left += run.operations;
  heartbeat_ = std::thread([this] { Heartbeat(); });
}

Progress::~Progress() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
  }
  wake_.notify_all();
  heartbeat_.join();
}

std::string Progress::Line(double now) const {
  std::string line = label_ + ": " + std::to_string(done_) + "/" + std::to_string(total_) + " runs, " +
                     std::to_string(failed_) + " failed, " + Duration(now) + " elapsed";
  if (done_ > 0 && done_ < total_ && operations_done_ > 0.0) {
    double left = 0.0;
    for (const auto& [name, family] : families_) left += family.operations_left * SecondsPerOperation(family);
    const RunWork& next = work_[static_cast<size_t>(done_)];
    const double current = now - last_finish_;
    const double current_run = next.operations * SecondsPerOperation(families_.at(next.family));
    left -= std::min(current, current_run);
    line += ", ETA " + Duration(std::max(0.0, left));
    if (current > current_run && current >= 1.0) line += ", current run " + Duration(current);
  }
  return line;
}

void Progress::Print(double now) {
  if (terminal_) {
    std::fprintf(stderr, "\r\033[K%s", Line(now).c_str());
    live_line_open_ = true;
  } else {
    std::fprintf(stderr, "%s\n", Line(now).c_str());
  }
  std::fflush(stderr);
  last_print_ = now;
}

double Progress::SecondsPerOperation(const Family& family) const {
  return family.operations_done > 0.0 ? family.seconds / family.operations_done : last_finish_ / operations_done_;
}

void Progress::Update(long long done, long long failed) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double now = clock_.Seconds();
  for (long long k = done_; k < done && k < total_; ++k) {  // the runs finished since the last update
    const RunWork& run = work_[static_cast<size_t>(k)];
    Family& family = families_[run.family];
    family.seconds += (now - last_finish_) / static_cast<double>(done - done_);
    family.operations_done += run.operations;
    family.operations_left -= run.operations;
    operations_done_ += run.operations;
  }
  done_ = done;
  failed_ = failed;
  last_finish_ = now;
  if (terminal_ ? now - last_print_ < 0.1
                : done == total_ || (last_print_ >= 0.0 && now - last_print_ < kPlainInterval))
    return;  // plain: Finish prints the last
  Print(now);
}

void Progress::Heartbeat() {
  const double interval = terminal_ ? 1.0 : kPlainInterval;
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopped_) {
    wake_.wait_for(lock, std::chrono::duration<double>(interval));
    if (stopped_) break;
    const double now = clock_.Seconds();
    // Only while a run goes on after the first one finished, and when nothing was printed lately.
    if (done_ > 0 && done_ < total_ && now - last_print_ >= interval) Print(now);
  }
}

void Progress::Note(const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::fprintf(stderr, "%s%s\n", live_line_open_ ? "\r\033[K" : "", message.c_str());
  if (live_line_open_) last_print_ = -1.0;  // redraw the live line at the next update
  live_line_open_ = false;
}

void Progress::Finish(long long done, long long failed) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = done;
  failed_ = failed;
  stopped_ = true;
  std::fprintf(stderr, "%s%s\n", live_line_open_ ? "\r\033[K" : "", Line(clock_.Seconds()).c_str());
  live_line_open_ = false;
  wake_.notify_all();
}

}  // namespace wsd
