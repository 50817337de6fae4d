#include "engine/thread_pool.h"

#include <chrono>

namespace has {
namespace {

// A sleeping waiter counts as idle: an offer queued now reaches it at its next wake-up.
struct CountedIdle {
  std::atomic<int>& idle;
  explicit CountedIdle(std::atomic<int>& i) : idle(i) { idle.fetch_add(1, std::memory_order_relaxed); }
  ~CountedIdle() { idle.fetch_sub(1, std::memory_order_relaxed); }
};

constexpr auto kPoll = std::chrono::milliseconds(1);

}  // namespace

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

void ThreadPool::push_offer(std::function<void()> offer) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    offers_.push_back(std::move(offer));
  }
  queued_.notify_one();
}

bool ThreadPool::take(std::function<void()>* job, bool offers_only) {
  std::deque<std::function<void()>>* from = !offers_.empty() ? &offers_ : offers_only ? nullptr : &tasks_;
  if (from == nullptr || from->empty()) return false;
  *job = std::move(from->front());
  from->pop_front();
  return true;
}

bool ThreadPool::run_one() {
  std::function<void()> job;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!take(&job, false)) return false;
  }
  job();
  return true;
}

bool ThreadPool::run_offer() {
  std::function<void()> job;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!take(&job, true)) return false;
  }
  job();
  return true;
}

void ThreadPool::wait_running_offers(std::unique_lock<std::mutex>& lock, std::condition_variable& cv,
                                     const std::function<bool()>& done) {
  while (!done()) {
    lock.unlock();
    const bool ran = run_offer();
    lock.lock();
    if (ran) continue;
    const CountedIdle idle(idle_);
    cv.wait_for(lock, kPoll, done);
  }
}

void ThreadPool::work() {
  for (;;) {
    std::function<void()> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      {
        const CountedIdle idle(idle_);
        queued_.wait(lock, [&] { return stopping_ || !tasks_.empty() || !offers_.empty(); });
      }
      if (!take(&job, false)) return;  // stopping, and nothing left to do
    }
    job();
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
    const CountedIdle idle(pool_.idle_);
    done_.wait_for(lock, kPoll, [&] { return pending_ == 0; });
  }
}

}  // namespace has
