#include "engine/thread_pool.h"

#include <chrono>

namespace has {

ThreadPool::ThreadPool(int workers) {
  for (int k = 0; k < workers; ++k) threads_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  queued_.notify_all();
  for (std::thread& t : threads_) t.join();
}

ThreadPool& ThreadPool::shared() {
  static ThreadPool pool(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  return pool;
}

void ThreadPool::push(std::function<void()> task) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    tasks_.push_back(std::move(task));
  }
  queued_.notify_one();
}

bool ThreadPool::run_one() {
  std::function<void()> task;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (tasks_.empty()) return false;
    task = std::move(tasks_.front());
    tasks_.pop_front();
  }
  task();
  return true;
}

void ThreadPool::work() {
  for (;;) {
    std::function<void()> task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      idle_.fetch_add(1, std::memory_order_relaxed);
      queued_.wait(lock, [&] { return stopping_ || !tasks_.empty(); });
      idle_.fetch_sub(1, std::memory_order_relaxed);
      if (tasks_.empty()) return;  // stopping, and nothing left to do
      task = std::move(tasks_.front());
      tasks_.pop_front();
    }
    task();
  }
}

void TaskGroup::run(std::function<void()> task) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++pending_;
  }
  pool_.push([this, task = std::move(task)] {
    task();
    std::lock_guard<std::mutex> lock(mutex_);
    if (--pending_ == 0) done_.notify_all();
  });
}

// Helps with queued work while the group is unfinished; sleeps briefly only when the
// queue is empty and the group's last tasks are running elsewhere.
void TaskGroup::wait() {
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (pending_ == 0) return;
    }
    if (pool_.run_one()) continue;
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait_for(lock, std::chrono::milliseconds(1), [&] { return pending_ == 0; });
  }
}

}  // namespace has
