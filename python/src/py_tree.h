// A Python gdch.Tree: a scenario's Game and the lock that keeps two Python threads (which
// run at once while calls release the GIL) from using its solve session together.
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include "core/api/gdch.h"

namespace gdch::python {

struct PyTree {
  PyTree(const Scenario& scenario, const std::string& source, int threads,
         const std::function<void(double)>& progress = {})
      : game(scenario, source, threads, progress) {}
  Game game;
  std::mutex lock;
};

using TreePtr = std::shared_ptr<PyTree>;

}  // namespace gdch::python
