// One pool of worker threads for every solve of a process (after MuJoCo MPC's
// ThreadPool): plan_best's starts and sibling plans, and every planner thread of the
// studio, share it instead of starting threads of their own, so two cores run two
// solves at a time however many plans are in flight.
//
// Work is grouped: TaskGroup::run() queues a task, TaskGroup::wait() returns when all
// of the group's tasks have finished. A waiting thread runs queued tasks itself (any
// group's) instead of sleeping, so a task may wait on a group of its own without
// deadlock, and a pool of size 0 runs everything on the waiting thread.
//
// Offers (engine/offered_task.h) queue apart and go first: small pieces of a running
// solve that never wait on anything. A thread that must wait for something else may
// run offers meanwhile (wait_running_offers), and counts as idle while it sleeps.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace has {

class ThreadPool {
 public:
  explicit ThreadPool(int workers);  // 0: tasks run only inside TaskGroup::wait()
  ~ThreadPool();                     // finishes the queued tasks, then joins
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int workers() const { return static_cast<int>(threads_.size()); }
  // Threads that would take an offer now: workers waiting for a task, and threads
  // asleep in TaskGroup::wait() or wait_running_offers() (a hint: one may be busy the
  // next moment, and then the offer's owner takes it back).
  int idle_workers() const { return idle_.load(std::memory_order_relaxed); }
  // Whether an offer made now would run on a core that is otherwise unused: a thread
  // is idle, and fewer threads compute for the pool (the caller counted) than the
  // machine has cores. An idle thread alone is not enough: a thread waiting for its
  // group beside two busy workers is idle, but the two cores are not.
  bool has_idle_core() const;

  // Waits on `cv` (with `lock` held, as std::condition_variable::wait) until `done()`,
  // running queued offers meanwhile. Offers never wait, so this never waits behind a
  // task that waits on the caller.
  void wait_running_offers(std::unique_lock<std::mutex>& lock, std::condition_variable& cv,
                           const std::function<bool()>& done);

  // The process's pool: one worker per hardware thread.
  static ThreadPool& shared();

 private:
  friend class TaskGroup;
  friend class OfferedTask;
  void push(std::function<void()> task);
  void push_offer(std::function<void()> offer);
  // Runs one queued offer (or, unless offers_only, task) on the calling thread; false
  // if none was queued.
  bool run_queued(bool offers_only);
  bool take(std::function<void()>* job, bool offers_only);  // with mutex_ held
  void work();

  std::mutex mutex_;
  std::condition_variable queued_;
  std::deque<std::function<void()>> tasks_;
  std::deque<std::function<void()>> offers_;
  bool stopping_ = false;
  std::atomic<int> idle_{0};
  std::atomic<int> busy_{0};  // threads running a job, less those waiting inside one
  const int cores_;
  std::vector<std::thread> threads_;
};

class TaskGroup {
 public:
  explicit TaskGroup(ThreadPool& pool) : pool_(pool) {}
  ~TaskGroup() { wait(); }
  TaskGroup(const TaskGroup&) = delete;
  TaskGroup& operator=(const TaskGroup&) = delete;

  void run(std::function<void()> task);
  void wait();

 private:
  ThreadPool& pool_;
  std::mutex mutex_;
  std::condition_variable done_;
  std::size_t pending_ = 0;
};

}  // namespace has
