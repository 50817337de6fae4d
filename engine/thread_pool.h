// One pool of worker threads for every solve of a process (after MuJoCo MPC's
// ThreadPool): plan_best's starts and sibling plans, and every planner thread of the
// studio, share it instead of starting threads of their own, so two cores run two
// solves at a time however many plans are in flight.
//
// Work is grouped: TaskGroup::run() queues a task, TaskGroup::wait() returns when all
// of the group's tasks have finished. A waiting thread runs queued tasks itself (any
// group's) instead of sleeping, so a task may wait on a group of its own without
// deadlock, and a pool of size 0 runs everything on the waiting thread.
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
  // Workers waiting for a task right now (a hint: one may be taken the next moment).
  int idle_workers() const { return idle_.load(std::memory_order_relaxed); }

  // The process's pool: one worker per hardware thread.
  static ThreadPool& shared();

 private:
  friend class TaskGroup;
  friend class OfferedTask;
  void push(std::function<void()> task);
  bool run_one();  // runs one queued task on the calling thread; false if none was queued
  void work();

  std::mutex mutex_;
  std::condition_variable queued_;
  std::deque<std::function<void()>> tasks_;
  bool stopping_ = false;
  std::atomic<int> idle_{0};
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
