#include "wsd/harness/progress.h"

#include <unistd.h>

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
    : total_(total), label_(std::move(label)), terminal_(::isatty(STDERR_FILENO) == 1) {}

std::string Progress::Line(long long done, long long failed) const {
  const double elapsed = clock_.Seconds();
  std::string line = label_ + ": " + std::to_string(done) + "/" + std::to_string(total_) + " runs, " +
                     std::to_string(failed) + " failed, " + Duration(elapsed) + " elapsed";
  if (done > 0 && done < total_) line += ", ETA " + Duration(elapsed / static_cast<double>(done) * (total_ - done));
  return line;
}

void Progress::Update(long long done, long long failed) {
  const double now = clock_.Seconds();
  if (terminal_) {
    if (now - last_print_ < 0.1) return;
    std::fprintf(stderr, "\r\033[K%s", Line(done, failed).c_str());
    live_line_open_ = true;
  } else {
    if (done == total_ || (last_print_ >= 0.0 && now - last_print_ < kPlainInterval)) return;  // Finish prints the last
    std::fprintf(stderr, "%s\n", Line(done, failed).c_str());
  }
  std::fflush(stderr);
  last_print_ = now;
}

void Progress::Note(const std::string& message) {
  std::fprintf(stderr, "%s%s\n", live_line_open_ ? "\r\033[K" : "", message.c_str());
  if (live_line_open_) last_print_ = -1.0;  // redraw the live line at the next update
  live_line_open_ = false;
}

void Progress::Finish(long long done, long long failed) {
  std::fprintf(stderr, "%s%s\n", live_line_open_ ? "\r\033[K" : "", Line(done, failed).c_str());
  live_line_open_ = false;
}

}  // namespace wsd
