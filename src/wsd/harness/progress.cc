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

EtaModel::EtaModel(const std::vector<RunWork>& work) {
  for (const RunWork& run : work) families_[run.family].operations_left += run.operations;
}

void EtaModel::Finished(const RunWork& run, double seconds) {
  Family& family = families_[run.family];
  family.seconds += seconds;
  family.operations_done += run.operations;
  family.operations_left -= run.operations;
  seconds_ += seconds;
  operations_done_ += run.operations;
}

double EtaModel::SecondsPerOperation(const Family& family) const {
  return family.operations_done > 0.0 ? family.seconds / family.operations_done : seconds_ / operations_done_;
}

EtaModel::Estimate EtaModel::Left(const RunWork& next, double current) const {
  Estimate estimate;
  if (operations_done_ <= 0.0) return estimate;
  for (const auto& entry : families_)
    estimate.seconds_left += std::max(0.0, entry.second.operations_left) * SecondsPerOperation(entry.second);
  estimate.next_run = next.operations * SecondsPerOperation(families_.at(next.family));
  estimate.seconds_left = std::max(0.0, estimate.seconds_left - std::min(current, estimate.next_run));
  return estimate;
}

Progress::Progress(std::vector<RunWork> work, std::string label)
    : total_(static_cast<long long>(work.size())),
      work_(std::move(work)),
      eta_(work_),
      label_(std::move(label)),
      terminal_(::isatty(STDERR_FILENO) == 1) {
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
    const double current = now - last_finish_;
    const EtaModel::Estimate estimate = eta_.Left(work_[static_cast<size_t>(done_)], current);
    line += ", ETA " + Duration(estimate.seconds_left);
    if (current > estimate.next_run && current >= 1.0) line += ", current run " + Duration(current);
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
  for (long long k = done_; k < done && k < total_; ++k)  // the runs finished since the last update
    eta_.Finished(work_[static_cast<size_t>(k)], (now - last_finish_) / static_cast<double>(done - done_));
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
