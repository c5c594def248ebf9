// ST-MR-IA-TD: the reward rules of Sec. 5.4.3 and Algorithm 10.

#include <gtest/gtest.h>

#include <random>

#include "iq/alloc/allocation.hpp"
#include "iq/alloc/instance_io.hpp"
#include "iq/alloc/optimum.hpp"
#include "test_helpers.hpp"

namespace iq::alloc {
namespace {

using testing::RecomputeUtility;
using testing::SmallRandomInstance;

Problem ThreeTasks() {
  Problem pb;
  pb.capability_costs = {0.0};
  pb.max_coalition_size = 1;
  pb.coordination_cost_per_robot = 0.0;
  for (int i = 0; i < 3; ++i) pb.robots.push_back(Robot{"r" + std::to_string(i), {1.0}});
  for (int l = 0; l < 3; ++l) pb.tasks.push_back(Task{"t" + std::to_string(l), {1.0}, 100.0});
  pb.dependencies.push_back(Dependency{0, {1}, 300.0});  // Gamma^p of t0
  pb.dependencies.push_back(Dependency{0, {2}, 30.0});   // Gamma^r of t0
  pb.Validate();
  return pb;
}

TEST(Dependencies, RewardRulesOfSection543) {
  const Problem pb = ThreeTasks();
  const DependencyModel deps(pb);
  ASSERT_EQ(deps.of(0).precedence.size(), 1u);
  ASSERT_EQ(deps.of(0).alternative.size(), 1u);
  EXPECT_DOUBLE_EQ(deps.EffectiveReward(0, {1, 0, 0}), 100.0);  // none satisfied
  EXPECT_DOUBLE_EQ(deps.EffectiveReward(0, {1, 1, 0}), 300.0);  // Gamma^p only
  EXPECT_DOUBLE_EQ(deps.EffectiveReward(0, {1, 0, 1}), 30.0);   // Gamma^r only
  EXPECT_DOUBLE_EQ(deps.EffectiveReward(0, {1, 1, 1}), 30.0);   // both: v_D^r
  std::vector<char> assigned{1, 0, 0};
  EXPECT_DOUBLE_EQ(deps.Influence(1, assigned), 200.0);  // t1 satisfies t0's precedence
  EXPECT_EQ(assigned, (std::vector<char>{1, 0, 0}));     // left unchanged
  EXPECT_DOUBLE_EQ(deps.Influence(2, assigned), -70.0);
  assigned = {0, 1, 1};
  EXPECT_DOUBLE_EQ(deps.Influence(0, assigned), -70.0);  // t0 joins with both satisfied
}

TEST(Dependencies, AlgorithmTenPrefersTheSetThatSatisfiesAPrecedence) {
  // Two robots: t0 and t1 together pay 300 + 100; t2 pays 150 alone.
  Problem pb;
  pb.capability_costs = {0.0};
  pb.max_coalition_size = 1;
  pb.coordination_cost_per_robot = 0.0;
  for (int i = 0; i < 2; ++i) pb.robots.push_back(Robot{"r" + std::to_string(i), {1.0}});
  pb.tasks.push_back(Task{"t0", {1.0}, 100.0});
  pb.tasks.push_back(Task{"t1", {1.0}, 100.0});
  pb.tasks.push_back(Task{"t2", {1.0}, 150.0});
  pb.dependencies.push_back(Dependency{0, {1}, 300.0});
  pb.Validate();
  const AssignmentSpace space(pb);
  for (const Method m : {Method::kAverageUtility, Method::kMaxUtility, Method::kResourceCentric,
                         Method::kResourceCentricApprox}) {
    const Allocation plain = SolveGreedy(space, m);
    const Allocation td = SolveWithDependencies(space, m);
    EXPECT_EQ(CheckAllocation(pb, td), "");
    EXPECT_DOUBLE_EQ(td.total_utility, 400.0) << MethodName(m);
    // Ignoring dependencies, MaxUtility grabs t2 first and ends at 250.
    if (m == Method::kMaxUtility) {
      EXPECT_DOUBLE_EQ(RecomputeUtility(pb, plain, true), 250.0);
    }
  }
  EXPECT_DOUBLE_EQ(SolveOptimum(space, true).allocation.total_utility, 400.0);
}

TEST(Dependencies, AlgorithmTenGivesValidSolutionsWithTheirTrueUtility) {
  std::mt19937_64 rng(31);
  for (int trial = 0; trial < 40; ++trial) {
    const Problem pb = SmallRandomInstance(rng, 4 + trial % 5, 3 + trial % 4, 1 + trial % 4, true, trial % 3 == 0);
    const AssignmentSpace space(pb);
    const double opt = ExhaustiveOptimum(space, true).total_utility;
    for (const Method m : {Method::kAverageUtility, Method::kMaxUtility, Method::kResourceCentric,
                           Method::kResourceCentricApprox}) {
      const Allocation a = SolveWithDependencies(space, m);
      EXPECT_EQ(CheckAllocation(pb, a), "") << MethodName(m);
      EXPECT_NEAR(a.total_utility, RecomputeUtility(pb, a, true), 1e-9) << MethodName(m);
      EXPECT_LE(a.total_utility, opt + 1e-9) << MethodName(m);
    }
  }
}

TEST(Dependencies, WithoutDependenciesAlgorithmTenReducesToTheMethod) {
  // With Gamma empty every candidate set is {t}: the outcome is a valid maximal greedy solution
  // whose value is the plain method's for MaxUtility (same criterion, global max each step).
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    const Problem pb = SmallRandomInstance(rng, 5, 4, 2, false);
    const AssignmentSpace space(pb);
    EXPECT_NEAR(SolveWithDependencies(space, Method::kMaxUtility).total_utility,
                SolveGreedy(space, Method::kMaxUtility).total_utility, 1e-9);
    EXPECT_NEAR(SolveWithDependencies(space, Method::kAverageUtility).total_utility,
                SolveGreedy(space, Method::kAverageUtility).total_utility, 1e-9);
  }
}

}  // namespace
}  // namespace iq::alloc
