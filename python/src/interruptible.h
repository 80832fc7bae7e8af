// Long calls from Python: the work runs with the GIL released on a worker thread while the
// calling (main) thread watches for Ctrl-C, so that Python threads run meanwhile and an
// interrupt is seen within 50 ms.
#pragma once

#include <atomic>
#include <exception>
#include <functional>

namespace gdch::python {

/// Runs `work` on a worker thread with the GIL released. On Ctrl-C (a pending Python signal)
/// it sets `*cancel` (when given) so that work that checks it stops early, waits for `work`
/// to return (what it throws then, seeing the cancel, is dropped) and raises
/// KeyboardInterrupt; or, when `interrupted` is given, returns normally
/// with `*interrupted` set (the interrupt consumed), so that the caller keeps what finished
/// and raises KeyboardInterrupt itself. An exception `work` throws is rethrown here. Call
/// with the GIL held.
void RunInterruptible(const std::function<void()>& work, std::atomic<bool>* cancel = nullptr,
                      bool* interrupted = nullptr);

}  // namespace gdch::python
