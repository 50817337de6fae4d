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

// The jobs the calling thread is inside (a job may wait and run another).
thread_local int jobs_here = 0;

// While a thread runs a job it computes for the pool...
struct CountedBusy {
  std::atomic<int>& busy;
  explicit CountedBusy(std::atomic<int>& b) : busy(b) {
    busy.fetch_add(1, std::memory_order_relaxed);
    ++jobs_here;
  }
  ~CountedBusy() {
    --jobs_here;
    busy.fetch_sub(1, std::memory_order_relaxed);
  }
};

// ... except while it sleeps inside one.
struct CountedRest {
  std::atomic<int>& busy;
  const bool in_job;
  explicit CountedRest(std::atomic<int>& b) : busy(b), in_job(jobs_here > 0) {
    if (in_job) busy.fetch_sub(1, std::memory_order_relaxed);
  }
  ~CountedRest() {
    if (in_job) busy.fetch_add(1, std::memory_order_relaxed);
  }
};

int hardware_cores() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

}  // namespace

ThreadPool::ThreadPool(int workers) : cores_(hardware_cores()) {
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
  static ThreadPool pool(hardware_cores());
  return pool;
}

bool ThreadPool::has_idle_core() const {
  const int computing = busy_.load(std::memory_order_relaxed) + (jobs_here > 0 ? 0 : 1);
  return idle_workers() > 0 && computing < cores_;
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

bool ThreadPool::run_queued(bool offers_only) {
  std::function<void()> job;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!take(&job, offers_only)) return false;
  }
  const CountedBusy busy(busy_);
  job();
  return true;
}

void ThreadPool::wait_running_offers(std::unique_lock<std::mutex>& lock, std::condition_variable& cv,
                                     const std::function<bool()>& done) {
  while (!done()) {
    lock.unlock();
    const bool ran = run_queued(true);
    lock.lock();
    if (ran) continue;
    const CountedRest rest(busy_);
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
    const CountedBusy busy(busy_);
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
    if (pool_.run_queued(false)) continue;
    std::unique_lock<std::mutex> lock(mutex_);
    const CountedRest rest(pool_.busy_);
    const CountedIdle idle(pool_.idle_);
    done_.wait_for(lock, kPoll, [&] { return pending_ == 0; });
  }
}

}  // namespace has
