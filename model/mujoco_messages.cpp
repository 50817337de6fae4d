#include "model/mujoco_messages.h"

#include <mujoco/mujoco.h>

#include <mutex>
#include <utility>

#include "model/ankle_model.h"

namespace has {
namespace {

// At most this many kept per thread: a diverging simulation may warn every step.
constexpr std::size_t kMaxKept = 100;

thread_local std::vector<std::string> warnings;

void keep_warning(const char* message) {
  if (warnings.size() < kMaxKept) warnings.emplace_back(message);
}

// MuJoCo calls exit() if the error handler returns; unwinding out of it is what its
// documentation offers instead (the engine is compiled with unwind tables).
[[noreturn]] void throw_error(const char* message) {
  throw ModelError(std::string("MuJoCo error: ") + message);
}

}  // namespace

void install_mujoco_message_handlers() {
  static std::once_flag installed;
  std::call_once(installed, [] {
    mju_user_warning = keep_warning;
    mju_user_error = throw_error;
  });
}

std::vector<std::string> take_mujoco_warnings() { return std::exchange(warnings, {}); }

}  // namespace has
