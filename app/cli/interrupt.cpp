#include "app/cli/interrupt.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>

namespace gdch::cli {
namespace {

std::atomic<int> g_interrupts{0};

void OnInterrupt(int) {
  if (g_interrupts.fetch_add(1) >= 1) _exit(130);
}

}  // namespace

void InstallInterruptHandler() {
  struct sigaction sa = {};
  sa.sa_handler = OnInterrupt;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
}

bool Interrupted() {
  return g_interrupts.load() > 0;
}

CancelOnInterrupt::CancelOnInterrupt(std::atomic<bool>* flag) : flag_(flag) {
  watcher_ = std::thread([this] {
    while (!stop_.load()) {
      if (Interrupted()) flag_->store(true);
      usleep(50000);
    }
  });
}

CancelOnInterrupt::~CancelOnInterrupt() {
  stop_ = true;
  watcher_.join();
}

Progress::Progress(const char* what, long total)
    : what_(what), total_(total), tty_(isatty(STDERR_FILENO)) {}

void Progress::Step(long done) {
  const int percent = total_ > 0 ? static_cast<int>(100 * done / total_) : 100;
  if (percent == last_percent_) return;
  // into a file or pipe: a line at most every few seconds, and the last one
  const auto now = std::chrono::steady_clock::now();
  if (!tty_ && last_percent_ >= 0 && done < total_ && now - last_line_ < kPlainLinePeriod) return;
  last_percent_ = percent;
  last_line_ = now;
  if (tty_) {
    const int width = 30, filled = width * percent / 100;
    std::fprintf(stderr, "\r%s [%.*s%*s] %3d%% (%ld/%ld)", what_, filled,
                 "##############################", width - filled, "", percent, done, total_);
  } else {
    std::fprintf(stderr, "%s: %d%% (%ld/%ld)\n", what_, percent, done, total_);
  }
  std::fflush(stderr);
}

void Progress::Finish() {
  if (tty_ && last_percent_ >= 0) std::fprintf(stderr, "\n");
}

}  // namespace gdch::cli
