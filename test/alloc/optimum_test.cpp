// The exact optimum: CBC's set-packing model against exhaustive search, and the 3-Partition
// construction of Theorem 5.4.1.

#include <gtest/gtest.h>

#include <random>

#include "iq/alloc/generators.hpp"
#include "iq/alloc/optimum.hpp"
#include "test_helpers.hpp"

namespace iq::alloc {
namespace {

using testing::RecomputeUtility;
using testing::SmallRandomInstance;

TEST(Optimum, CbcAgreesWithExhaustiveSearch) {
  std::mt19937_64 rng(123);
  for (int trial = 0; trial < 60; ++trial) {
    const bool td = trial % 2 == 1;
    const Problem pb = SmallRandomInstance(rng, 3 + trial % 5, 2 + trial % 4, 1 + trial % 4, td, trial % 3 == 0);
    const AssignmentSpace space(pb);
    const Allocation brute = ExhaustiveOptimum(space, td);
    for (const bool prune : {true, false}) {
      OptimumOptions o;
      o.dominance_pruning = prune;
      const OptimumResult cbc = SolveOptimum(space, td, o);
      EXPECT_TRUE(cbc.proven_optimal);
      EXPECT_EQ(CheckAllocation(pb, cbc.allocation), "");
      EXPECT_NEAR(cbc.allocation.total_utility, brute.total_utility, 1e-6) << "trial " << trial << " td " << td;
      EXPECT_NEAR(cbc.allocation.total_utility, RecomputeUtility(pb, cbc.allocation, td), 1e-9);
      EXPECT_GE(cbc.bound, cbc.allocation.total_utility - 1e-6);
      EXPECT_LE(cbc.bound, brute.total_utility + 1e-6);
    }
  }
}

TEST(Optimum, DominancePruningKeepsOnlyMinimalCoalitionsUnderLinearCost) {
  // Cost = 4n: a coalition is dominated exactly when a proper subset is feasible.
  std::mt19937_64 rng(4);
  const Problem pb = SmallRandomInstance(rng, 7, 4, 4, false);
  const AssignmentSpace space(pb);
  const std::vector<int> kept = NonDominatedAssignments(space);
  std::vector<char> is_kept(space.size(), 0);
  for (const int m : kept) is_kept[m] = 1;
  for (int m = 0; m < space.size(); ++m) {
    bool has_feasible_subset = false;
    for (int x = space.task_begin(space[m].task); x < space.task_begin(space[m].task + 1); ++x) {
      has_feasible_subset = has_feasible_subset ||
          (x != m && (space[x].mask & ~space[m].mask) == 0);
    }
    EXPECT_EQ(is_kept[m] != 0, !has_feasible_subset) << m;
  }
}

TEST(Optimum, ThreePartitionConstructionOfTheorem541) {
  // S = {e_j}, M = 3, B = 30, B/4 < e < B/2; a 3-partition exists: {8,10,12} {9,9,12} {11,8,11}.
  const std::vector<int> yes{8, 10, 12, 9, 9, 12, 11, 8, 11};
  const double theta = 5.0;
  const Problem pb = ThreePartitionInstance(yes, 3, theta);
  ASSERT_EQ(pb.dependencies.size(), 1u);
  EXPECT_DOUBLE_EQ(pb.dependencies[0].reward, 3 * theta - 2);
  const AssignmentSpace space(pb);
  const OptimumResult opt = SolveOptimum(space, true);
  EXPECT_TRUE(opt.proven_optimal);
  EXPECT_NEAR(opt.allocation.total_utility, 3 * theta, 1e-9);  // M * theta
  ASSERT_EQ(opt.allocation.assignments.size(), 3u);
  for (const ChosenAssignment& a : opt.allocation.assignments) {
    ASSERT_EQ(a.robots.size(), 3u);
    int sum = 0;
    for (const int r : a.robots) sum += yes[r];
    EXPECT_EQ(sum, 30);
  }
  EXPECT_NEAR(ExhaustiveOptimum(space, true).total_utility, 3 * theta, 1e-9);

  // No 3-partition (sum 90, B = 30; checked by hand: the 13 needs {8, 9} and there is no 9):
  // not all M tasks can be done, so the optimum stays below M.
  const std::vector<int> no{8, 8, 8, 8, 10, 11, 12, 12, 13};
  const Problem pn = ThreePartitionInstance(no, 3, theta);
  const AssignmentSpace sn(pn);
  const OptimumResult on = SolveOptimum(sn, true);
  EXPECT_TRUE(on.proven_optimal);
  EXPECT_LT(on.allocation.total_utility, 3.0);
  EXPECT_NEAR(on.allocation.total_utility, ExhaustiveOptimum(sn, true).total_utility, 1e-9);
}

TEST(Optimum, TimeLimitedRunReportsABound) {
  std::mt19937_64 rng(77);
  RandomInstanceSpec spec;
  spec.robots = 14;
  spec.tasks = 10;
  spec.max_coalition_size = 4;
  const Problem pb = GenerateRandomInstance(spec, rng);
  const AssignmentSpace space(pb);
  OptimumOptions o;
  o.time_limit_seconds = 30.0;
  const OptimumResult r = SolveOptimum(space, false, o);
  EXPECT_EQ(CheckAllocation(pb, r.allocation), "");
  EXPECT_GE(r.bound + 1e-6, r.allocation.total_utility);
  if (r.proven_optimal) {
    EXPECT_GE(r.allocation.total_utility + 1e-6, SolveGreedy(space, Method::kResourceCentric).total_utility);
  }
}

}  // namespace
}  // namespace iq::alloc
