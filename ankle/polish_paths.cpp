#include "ankle/polish_paths.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace has {

PolishPaths::PolishPaths(int polishes, ThreadPool* pool)
    : pool_(pool),
      paths_(static_cast<std::size_t>(std::max(polishes, 0))), done_(paths_.size(), false), joined_(paths_.size(), -1) {}

void PolishPaths::check(int k) const {
  if (k < 0 || k >= static_cast<int>(paths_.size())) {
    throw std::out_of_range("PolishPaths: polish " + std::to_string(k) + " of " + std::to_string(paths_.size()));
  }
}

bool PolishPaths::covers(const Passed& earlier, const PolishPoint& point) {
  return std::abs(point.cost - earlier.cost) <= kSameCost * std::abs(earlier.cost) &&
         earlier.solves_left >= point.solves_left && earlier.rounds_left >= point.rounds_left;
}

int PolishPaths::join(int k, const PolishPoint& point) {
  check(k);
  std::unique_lock<std::mutex> lock(mutex_);
  const int last = k - kGap;  // the latest polish k may join
  const auto earlier_done = [&] {
    return std::all_of(done_.begin(), done_.begin() + std::max(last + 1, 0), [](bool d) { return d; });
  };
  if (pool_) {
    pool_->wait_running_offers(lock, finished_, earlier_done);
  } else {
    finished_.wait(lock, earlier_done);
  }
  for (int j = 0; j <= last; ++j) {
    const std::map<TautSchedule, Passed>& path = paths_[static_cast<std::size_t>(j)];
    const auto it = path.find(point.schedule);
    if (it != path.end() && covers(it->second, point)) return joined_[static_cast<std::size_t>(k)] = j;
  }
  paths_[static_cast<std::size_t>(k)].emplace(point.schedule, Passed{point.cost, point.solves_left, point.rounds_left});
  return -1;
}

void PolishPaths::done(int k) {
  check(k);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_[static_cast<std::size_t>(k)] = true;
  }
  finished_.notify_all();
}

int PolishPaths::joined(int k) const {
  check(k);
  std::lock_guard<std::mutex> lock(mutex_);
  return joined_[static_cast<std::size_t>(k)];
}

}  // namespace has
