// certify/polish_sources.h: which runs the certificate's mode polish starts from.
#include <gtest/gtest.h>

#include <vector>

#include "certify/polish_sources.h"

namespace has {
namespace {

CertifyStart run(const char* label, double cost, const char* kept_stage, const char* status) {
  CertifyStart r;
  r.label = label;
  r.cost = cost;
  r.kept_stage = kept_stage;
  r.status = status;
  return r;
}

// Costs distinct and out of order, every kind of run present: the run from the plan
// (cheapest of all), one that kept nothing, one "same as" an earlier start (cheaper
// than the two that must win), and a tie between two starts.
std::vector<CertifyStart> runs() {
  return {run("ilqg", 0.0015, "hard", "success"),
          run("zero", 0.9, "", "failed"),
          run("straight line", 11.8, "smooth 0.005", "success"),
          run("random 1", 0.004, "hard", "same as straight line"),
          run("random 2", 0.07, "hard", "max_iterations"),
          run("random 3", 0.0017, "smooth 0.005", "success"),
          run("random 4", 0.07, "hard", "success")};
}

TEST(PolishSources, TheCheapestDistinctRunsOtherThanThePlansOwn) {
  // Catches the run from the plan taking a slot (random-2011-095 lost its best polish
  // source, "random 3", that way), a "same as" or empty run counted, a wrong order.
  EXPECT_EQ(cheapest_distinct_runs(runs(), 2, 0), (std::vector<std::size_t>{5, 4}));
}

TEST(PolishSources, WithoutAPlanEveryDistinctRunCompetes) {
  const std::vector<CertifyStart> r = runs();
  EXPECT_EQ(cheapest_distinct_runs(r, 2, r.size()), (std::vector<std::size_t>{0, 5}));
}

TEST(PolishSources, ATieGoesToTheEarlierStartAndTheCountBounds) {
  const std::vector<CertifyStart> r = runs();
  EXPECT_EQ(cheapest_distinct_runs(r, 3, 0), (std::vector<std::size_t>{5, 4, 6}));
  EXPECT_EQ(cheapest_distinct_runs(r, 10, 0), (std::vector<std::size_t>{5, 4, 6, 2}));
  EXPECT_TRUE(cheapest_distinct_runs(r, 0, 0).empty());
}

}  // namespace
}  // namespace has
