// Ctrl-C handling for long verbs: the first SIGINT asks the job to stop after the work in
// hand (finished work is kept); a second one ends the process at once.
#pragma once

#include <atomic>
#include <chrono>
#include <thread>

namespace gdch::cli {

/// Installs the handler; call once before a long job.
void InstallInterruptHandler();
/// True once SIGINT has been received.
bool Interrupted();

/// Sets `flag` once SIGINT arrives, polling every 50 ms on its own thread until destroyed
/// (core jobs take a cancel flag, not a signal).
class CancelOnInterrupt {
 public:
  explicit CancelOnInterrupt(std::atomic<bool>* flag);
  ~CancelOnInterrupt();
  CancelOnInterrupt(const CancelOnInterrupt&) = delete;
  CancelOnInterrupt& operator=(const CancelOnInterrupt&) = delete;

 private:
  std::atomic<bool>* flag_;
  std::atomic<bool> stop_{false};
  std::thread watcher_;
};

/// A progress line on stderr: redrawn in place on a terminal at each percent; into a file or
/// pipe a plain line at most every 5 s, and one when the job is done.
class Progress {
 public:
  Progress(const char* what, long total);
  void Step(long done);
  void Finish();

 private:
  const char* what_;
  long total_;
  static constexpr std::chrono::seconds kPlainLinePeriod{5};
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point last_line_;
  bool tty_;
};

}  // namespace gdch::cli
