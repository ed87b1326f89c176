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

Progress::Progress(long long total, std::string label)
    : total_(total), label_(std::move(label)), terminal_(::isatty(STDERR_FILENO) == 1) {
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
  if (done_ > 0 && done_ < total_) {
    const double mean = last_finish_ / static_cast<double>(done_), current = now - last_finish_;
    const double left = mean * static_cast<double>(total_ - done_ - 1) + std::max(0.0, mean - current);
    line += ", ETA " + Duration(left);
    if (current > mean && current >= 1.0) line += ", current run " + Duration(current);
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

void Progress::Update(long long done, long long failed) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double now = clock_.Seconds();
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
