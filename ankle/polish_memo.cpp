#include "ankle/polish_memo.h"

#include <cstring>

namespace has {

// The controls' bytes (bit-equal controls, not nearly equal ones), then one byte per
// muscle and knot, then the rows flag.
std::string PolishMemo::key(const TautSchedule& schedule, const std::vector<Control>& controls, bool rows) {
  const std::size_t control_bytes = controls.size() * sizeof(Control);
  std::string k(control_bytes + 2 * schedule.size() + 1, '\0');
  if (control_bytes > 0) std::memcpy(k.data(), controls.data(), control_bytes);
  std::size_t at = control_bytes;
  for (const std::array<bool, 2>& modes : schedule) {
    k[at++] = modes[0] ? '1' : '0';
    k[at++] = modes[1] ? '1' : '0';
  }
  k[at] = rows ? 'r' : 'n';
  return k;
}

std::shared_ptr<const PolishSolve> PolishMemo::find(const TautSchedule& schedule, const std::vector<Control>& controls,
                                                    bool rows) const {
  const std::string k = key(schedule, controls, rows);
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = answers_.find(k);
  return it == answers_.end() ? nullptr : it->second;
}

// Two threads may solve the same thing at once; both answers are the same bits, and
// the first one recorded stays.
void PolishMemo::insert(const TautSchedule& schedule, const std::vector<Control>& controls, bool rows,
                        std::shared_ptr<const PolishSolve> answer) {
  std::string k = key(schedule, controls, rows);
  std::lock_guard<std::mutex> lock(mutex_);
  answers_.emplace(std::move(k), std::move(answer));
}

int PolishMemo::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(answers_.size());
}

}  // namespace has
