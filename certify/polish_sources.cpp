#include "certify/polish_sources.h"

#include <algorithm>

namespace has {

std::vector<std::size_t> cheapest_distinct_runs(const std::vector<CertifyStart>& runs, std::size_t count,
                                                std::size_t excluded) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const CertifyStart& r = runs[i];
    if (i != excluded && !r.kept_stage.empty() && r.status.rfind("same as", 0) != 0) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return runs[a].cost < runs[b].cost; });
  if (order.size() > count) order.resize(count);
  return order;
}

}  // namespace has
