// The four heuristics of Ch. 5 and the properties the dissertation proves about them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "iq/alloc/allocation.hpp"
#include "iq/alloc/greedy.hpp"
#include "iq/alloc/instance_io.hpp"
#include "iq/alloc/optimum.hpp"
#include "test_helpers.hpp"

namespace iq::alloc {
namespace {

using testing::RecomputeUtility;
using testing::SmallRandomInstance;

constexpr Method kAll[] = {Method::kAverageUtility, Method::kMaxUtility, Method::kResourceCentric,
                           Method::kResourceCentricOracle, Method::kResourceCentricApprox};

std::vector<std::string> TaskIds(const Problem& pb, const Allocation& a) {
  std::vector<std::string> ids;
  for (const ChosenAssignment& c : a.assignments) ids.push_back(pb.tasks[c.task].id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

TEST(Greedy, EveryMethodReturnsAValidMaximalSolutionWithItsTrueUtility) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    const int robots = 3 + trial % 6;
    const Problem pb = SmallRandomInstance(rng, robots, 2 + trial % 5, 1 + trial % 4, false, trial % 3 == 0);
    const AssignmentSpace space(pb);
    GreedySolver solver(space);
    for (const Method m : kAll) {
      const GreedyResult r = solver.Run(m);
      const Allocation a = MakeAllocation(space, r.chosen, false);
      EXPECT_EQ(CheckAllocation(pb, a), "") << MethodName(m) << " trial " << trial;
      EXPECT_NEAR(a.total_utility, RecomputeUtility(pb, a, false), 1e-9) << MethodName(m);
      // Greedy stops only when every assignment conflicts with a chosen one.
      for (int x = 0; x < space.size(); ++x) {
        bool blocked = false;
        for (const int c : r.chosen) blocked = blocked || Conflicts(space[x], space[c]);
        EXPECT_TRUE(blocked) << MethodName(m) << " left assignment " << x << " unblocked";
      }
    }
  }
}

TEST(Greedy, MotivatingExampleOfSection531) {
  const Problem from_file = LoadProblem(std::string(IQ_ALLOC_CONFIG_DIR) + "/motivating_example.json");
  for (const Problem& pb : {from_file, MotivatingExample()}) {
    const AssignmentSpace space(pb);
    const std::vector<std::string> only_t1{"t1"};
    const std::vector<std::string> others{"t2", "t3", "t4"};
    EXPECT_EQ(TaskIds(pb, SolveGreedy(space, Method::kAverageUtility)), only_t1);
    EXPECT_EQ(TaskIds(pb, SolveGreedy(space, Method::kMaxUtility)), only_t1);
    EXPECT_EQ(TaskIds(pb, SolveGreedy(space, Method::kResourceCentric)), others);
    EXPECT_EQ(TaskIds(pb, SolveGreedy(space, Method::kResourceCentricOracle)), others);
    EXPECT_EQ(TaskIds(pb, SolveGreedy(space, Method::kResourceCentricApprox)), others);
  }
}

TEST(Greedy, TiesGoToTheLowestTaskThenTheSmallestCoalition) {
  // Four identical robots, two identical tasks, k = 2: every singleton ties, every pair ties.
  Problem pb;
  pb.capability_costs = {0.0};
  pb.max_coalition_size = 2;
  pb.coordination_cost_per_robot = 1.0;
  for (int i = 0; i < 4; ++i) pb.robots.push_back(Robot{"r" + std::to_string(i), {1.0}});
  pb.tasks.push_back(Task{"a", {1.0}, 10.0});
  pb.tasks.push_back(Task{"b", {1.0}, 10.0});
  pb.Validate();
  const AssignmentSpace space(pb);
  for (const Method m : kAll) {
    const Allocation a = SolveGreedy(space, m);
    ASSERT_EQ(a.assignments.size(), 2u) << MethodName(m);
    EXPECT_EQ(a.assignments[0].task, 0) << MethodName(m);
    EXPECT_EQ(a.assignments[0].robots, std::vector<int>{0}) << MethodName(m);
    EXPECT_EQ(a.assignments[1].task, 1) << MethodName(m);
    EXPECT_EQ(a.assignments[1].robots, std::vector<int>{1}) << MethodName(m);
  }
}

TEST(Greedy, FastResourceCentricAgreesWithTheAlgorithm8Oracle) {
  std::mt19937_64 rng(2024);
  int compared_steps = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const Problem pb = SmallRandomInstance(rng, 3 + trial % 7, 2 + trial % 6, 1 + trial % 5, false, trial % 2 == 0);
    const AssignmentSpace space(pb);
    GreedySolver solver(space);
    // Scores of every assignment at every step of the oracle's run match the fast formula.
    solver.Run(Method::kResourceCentricOracle, [&](const GreedyStep& step) {
      GreedySolver other(space);
      const std::vector<double> fast = other.Score(Method::kResourceCentric, *step.remaining);
      for (std::size_t i = 0; i < fast.size(); ++i) {
        ASSERT_NEAR(fast[i], (*step.scores)[i], 1e-9 * (1.0 + std::abs(fast[i])));
      }
      ++compared_steps;
    });
    const GreedyResult fast = solver.Run(Method::kResourceCentric);
    const GreedyResult oracle = solver.Run(Method::kResourceCentricOracle);
    EXPECT_EQ(fast.chosen, oracle.chosen) << "trial " << trial;
  }
  EXPECT_GT(compared_steps, 150);
}

TEST(Greedy, RhoSumsToZeroAtEveryStep) {
  // Proof of Theorem 5.3.3, Eq. 5.10-5.11: the sum of rho over the remaining assignments is 0.
  std::mt19937_64 rng(5);
  int steps = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Problem pb = SmallRandomInstance(rng, 4 + trial % 5, 3 + trial % 4, 2 + trial % 3, false);
    const AssignmentSpace space(pb);
    GreedySolver solver(space);
    for (const Method m : {Method::kResourceCentric, Method::kResourceCentricOracle}) {
      solver.Run(m, [&](const GreedyStep& step) {
        double sum = 0.0, scale = 0.0;
        for (std::size_t i = 0; i < step.remaining->size(); ++i) {
          sum += (*step.scores)[i];
          scale += space[(*step.remaining)[i]].utility;
        }
        EXPECT_NEAR(sum, 0.0, 1e-9 * scale);
        // Hence the chosen rho is non-negative (Eq. 5.12).
        const auto pos = std::find(step.remaining->begin(), step.remaining->end(), step.chosen);
        EXPECT_GE((*step.scores)[pos - step.remaining->begin()], -1e-9 * scale);
        ++steps;
      });
    }
  }
  EXPECT_GT(steps, 80);
}

TEST(Greedy, ResourceCentricIsWithinItsWorstCaseRatio) {
  // Theorem 5.3.3: S* <= min(2k + 2, max_{m in S*} |M_m(1)|) * S_RC.
  std::mt19937_64 rng(99);
  int checked = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int k = 1 + trial % 3;
    const Problem pb = SmallRandomInstance(rng, 4 + trial % 4, 3 + trial % 3, k, false, trial % 2 == 1);
    const AssignmentSpace space(pb);
    if (space.size() == 0) continue;
    const Allocation rc = SolveGreedy(space, Method::kResourceCentric);
    const Allocation opt = ExhaustiveOptimum(space, false);
    long max_conflicts = 0;
    for (const ChosenAssignment& c : opt.assignments) {
      std::uint64_t mask = 0;
      for (const int r : c.robots) mask |= std::uint64_t{1} << r;
      long n = 0;
      for (const Assignment& a : space.assignments()) n += (a.task == c.task || (a.mask & mask)) ? 1 : 0;
      max_conflicts = std::max(max_conflicts, n);
    }
    const double theta = std::min<double>(2.0 * pb.effective_k() + 2.0, static_cast<double>(max_conflicts));
    EXPECT_LE(opt.total_utility, theta * rc.total_utility + 1e-9) << "trial " << trial;
    EXPECT_LE(rc.total_utility, opt.total_utility + 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

TEST(Greedy, ApproxScoresFollowEquation523) {
  // Motivating example: theta_{r1,t2} = 1 (r1 is needed by every t2 coalition), so E(r1) counts
  // t2 at full weight and rho-hat of {r1,r2,r3} -> t1 falls below that of the t2..t4 coalitions.
  const Problem pb = MotivatingExample();
  const AssignmentSpace space(pb);
  GreedySolver solver(space);
  std::vector<int> all(space.size());
  std::iota(all.begin(), all.end(), 0);
  const std::vector<double> s = solver.Score(Method::kResourceCentricApprox, all);
  // Hand computation: assignments: t1 x1 (U 98), t2..t4 x9 each (U 97).
  // r1: M_r1 = {t1} + 9 of t2; theta(r1,t1) = 1, theta(r1,t2) = 9/9 = 1 -> E = (98 + 9*97)/10.
  // d1: in 3 coalitions of each of t2..t4; theta(d1,t) = 3/9 -> E = (9 * 97/3) / 9 = 97/3.
  const double e_r = (98.0 + 9 * 97.0) / 10.0;
  const double e_d = 97.0 / 3.0;
  ASSERT_EQ(space.task_begin(1), 1);
  EXPECT_NEAR(s[0], 98.0 - 3 * e_r, 1e-9);
  for (int m = 1; m < space.size(); ++m) EXPECT_NEAR(s[m], 97.0 - e_r - 2 * e_d, 1e-9);
}

TEST(CoalitionTable, RankOfEqualsTheLookupForEveryCoalitionAndItsSubsets) {
  for (const auto& [n, k] : std::vector<std::pair<int, int>>{{1, 1}, {5, 2}, {7, 7}, {9, 4}, {12, 5}, {20, 3}}) {
    const CoalitionTable table(n, k);
    table.BuildSubsets();
    for (int c = 0; c < table.size(); ++c) {
      ASSERT_EQ(table.RankOf(table.mask(c)), c) << "n " << n << " k " << k;
      ASSERT_EQ(table.IdOf(table.mask(c)), c);
      for (const int* s = table.subsets_begin(c); s != table.subsets_end(c); ++s) {
        ASSERT_EQ(table.mask(*s) & ~table.mask(c), 0u) << "subset ids point at subsets";
      }
      ASSERT_EQ(table.num_subsets(c), (1 << table.coalition_size(c)) - 1);
    }
  }
}

}  // namespace
}  // namespace iq::alloc
