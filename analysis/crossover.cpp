#include "analysis/crossover.h"

#include <vector>

namespace has::analysis {
namespace {

std::vector<double> tails(const std::vector<double>& power) {
  std::vector<double> tail(power.size() + 1, 0.0);
  for (std::size_t k = power.size(); k-- > 0;) tail[k] = tail[k + 1] + power[k];
  tail.pop_back();
  return tail;
}

}  // namespace

Crossover torque_crossover(const TorqueSpectra& spectra) {
  const std::vector<double> tail_a = tails(spectra.power_a);
  const std::vector<double> tail_m = tails(spectra.power_m);
  Crossover crossover;
  if (tail_a.empty()) return crossover;
  const double whole = tail_a[0] + tail_m[0];
  if (!(whole > 0.0)) return crossover;
  std::size_t compared = 0;
  while (compared < tail_a.size() && tail_a[compared] + tail_m[compared] > kNegligiblePower * whole)
    ++compared;
  crossover.compared_bins = static_cast<int>(compared);
  // The first bin of the motor's current lead; `compared` while the muscles lead.
  std::size_t lead_begins = compared;
  for (std::size_t k = 0; k < compared; ++k) {
    const bool motor_leads = tail_m[k] > tail_a[k];
    const bool motor_led = k > 0 && lead_begins < k;
    if (k > 0 && motor_leads != motor_led) ++crossover.sign_changes;
    if (!motor_leads) lead_begins = compared;
    else if (!motor_led) lead_begins = k;
  }
  if (lead_begins < compared) crossover.frequency_hz = spectra.frequency[lead_begins];
  return crossover;
}

}  // namespace has::analysis
