#include "engine/offered_task.h"

#include <atomic>
#include <condition_variable>
#include <mutex>

namespace has {

// Whoever moves `state` from kOffered first holds the body. The pool's entry keeps
// this alive, since it may be popped long after the owner has settled the task.
struct OfferedTask::Shared {
  enum State { kOffered, kWorking, kTaken, kFinished };
  std::atomic<int> state{kOffered};
  std::function<void()> body;
  std::mutex mutex;
  std::condition_variable finished;
};

OfferedTask::OfferedTask(ThreadPool& pool, std::function<void()> body) : shared_(std::make_shared<Shared>()) {
  shared_->body = std::move(body);
  pool.push_offer([shared = shared_] {
    int offered = Shared::kOffered;
    if (!shared->state.compare_exchange_strong(offered, Shared::kWorking)) return;
    shared->body();
    {
      std::lock_guard<std::mutex> lock(shared->mutex);
      shared->state.store(Shared::kFinished);
    }
    shared->finished.notify_all();
  });
}

OfferedTask::~OfferedTask() { join(); }

bool OfferedTask::take() {
  int offered = Shared::kOffered;
  return shared_->state.compare_exchange_strong(offered, Shared::kTaken);
}

void OfferedTask::wait_for_worker() {
  std::unique_lock<std::mutex> lock(shared_->mutex);
  shared_->finished.wait(lock, [&] { return shared_->state.load() == Shared::kFinished; });
}

void OfferedTask::join() {
  if (settled_) return;
  settled_ = true;
  if (take()) {
    shared_->body();
    return;
  }
  wait_for_worker();
}

bool OfferedTask::cancel() {
  if (settled_) return false;
  settled_ = true;
  if (take()) return false;
  wait_for_worker();
  return true;
}

}  // namespace has
