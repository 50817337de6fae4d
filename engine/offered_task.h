// A piece of work split off for the pool that its owner can take back (MuJoCo MPC's
// parallel line search and derivatives): a worker that is idle runs it, and when the
// owner needs it and no worker has started it, the owner runs it itself, or drops it
// if it is no longer wanted. Unlike TaskGroup::wait(), the owner never runs another
// group's task meanwhile, so a solve that offers work to a busy pool takes no longer
// than doing it alone (plus an offer), and cannot block behind a task that waits on it.
#pragma once

#include <functional>
#include <memory>

#include "engine/thread_pool.h"

namespace has {

class OfferedTask {
 public:
  // Queues `body` on the pool. It runs at most once, on a worker or in join().
  OfferedTask(ThreadPool& pool, std::function<void()> body);
  ~OfferedTask();  // join()
  OfferedTask(const OfferedTask&) = delete;
  OfferedTask& operator=(const OfferedTask&) = delete;

  // Runs the body here if no worker has started it, else waits until it has finished.
  void join();
  // Drops the body if no worker has started it, else waits until it has finished.
  // True when it ran (the owner may need to know which buffers it wrote).
  bool cancel();

 private:
  struct Shared;
  bool take();  // true: the owner now holds the body (no worker will run it)
  void wait_for_worker();

  std::shared_ptr<Shared> shared_;
  bool settled_ = false;
};

}  // namespace has
