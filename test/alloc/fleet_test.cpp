// The fleet-size path (fleet.hpp) against today's AssignmentSpace + GreedySolver: the same
// coalitions, the same assignment space, and the same choices (same assignments in the same
// order, same total utility) for AverageUtility, MaxUtility and ResourceCentricApprox on many
// seeds and sizes; beyond 64 robots, against a plain re-implementation of the greedy loop; and
// the memory guards of the generators and spaces (issue 18, "Bad input").

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "iq/alloc/allocation.hpp"
#include "iq/alloc/fleet.hpp"
#include "iq/alloc/generators.hpp"
#include "iq/alloc/memory.hpp"
#include "iq/alloc/optimum.hpp"
#include "test_helpers.hpp"

namespace iq::alloc {
namespace {

constexpr Method kFleetMethods[] = {Method::kAverageUtility, Method::kMaxUtility,
                                    Method::kResourceCentricApprox};

/// The problem on which a comparison failed, for the failure message.
std::string Describe(const Problem& pb, Method m, int trial) {
  return MethodName(m) + " trial " + std::to_string(trial) + ": " + std::to_string(pb.num_robots()) +
         " robots, " + std::to_string(pb.num_tasks()) + " tasks, k = " + std::to_string(pb.max_coalition_size);
}

void ExpectSameSpace(const Problem& pb) {
  const AssignmentSpace old_space(pb);
  const FleetSpace fleet(pb);
  const CoalitionTable& ct = old_space.coalitions();
  ASSERT_EQ(fleet.num_coalitions(), ct.size());
  for (int c = 0; c < ct.size(); ++c) {
    ASSERT_EQ(fleet.coalition_size(c), ct.coalition_size(c));
    for (int j = 0; j < ct.coalition_size(c); ++j) ASSERT_EQ(fleet.members(c)[j], ct.members_begin(c)[j]);
  }
  ASSERT_EQ(fleet.size(), static_cast<std::size_t>(old_space.size()));
  for (int l = 0; l < pb.num_tasks(); ++l) {
    const int begin = old_space.task_begin(l);
    ASSERT_EQ(fleet.task_coalitions(l).size(), static_cast<std::size_t>(old_space.task_begin(l + 1) - begin));
    for (std::size_t i = 0; i < fleet.task_coalitions(l).size(); ++i) {
      const Assignment& a = old_space[begin + static_cast<int>(i)];
      EXPECT_EQ(static_cast<int>(fleet.task_coalitions(l)[i]), a.coalition);
      EXPECT_EQ(fleet.task_utilities(l)[i], a.utility);  // bit for bit
      EXPECT_EQ(fleet.Utility(a.coalition, l), a.utility);
      EXPECT_TRUE(fleet.Contains(a.coalition, l));
    }
  }
}

/// Runs every fleet method and today's solver; returns the number of comparisons made.
int ExpectSameChoices(const Problem& pb, int trial) {
  const AssignmentSpace old_space(pb);
  const FleetSpace fleet(pb);
  GreedySolver solver(old_space);
  for (const Method m : kFleetMethods) {
    const GreedyResult old_run = solver.Run(m);
    const FleetResult new_run = RunFleetGreedy(fleet, m);
    std::vector<FleetChoice> old_choices;
    for (const int x : old_run.chosen) old_choices.push_back(FleetChoice{old_space[x].task, old_space[x].coalition});
    EXPECT_EQ(new_run.chosen.size(), old_choices.size()) << Describe(pb, m, trial);
    EXPECT_TRUE(new_run.chosen == old_choices) << Describe(pb, m, trial);
    if (new_run.chosen.size() != old_choices.size()) continue;
    for (std::size_t i = 0; i < old_run.scores.size(); ++i) {
      if (m == Method::kResourceCentricApprox && i > 0) {
        // Later RCA scores come from sums kept by subtraction: equal up to rounding.
        EXPECT_NEAR(new_run.scores[i], old_run.scores[i], 1e-9 * (1.0 + std::abs(old_run.scores[i])))
            << Describe(pb, m, trial) << " step " << i;
      } else {
        EXPECT_EQ(new_run.scores[i], old_run.scores[i]) << Describe(pb, m, trial) << " step " << i;
      }
    }
    const Allocation a = SolveGreedy(old_space, m);
    const Allocation b = SolveFleetGreedy(fleet, m);
    EXPECT_EQ(a.total_utility, b.total_utility) << Describe(pb, m, trial);  // same terms, same order
    EXPECT_EQ(CheckAllocation(pb, b), "") << Describe(pb, m, trial);
  }
  return 3;
}

TEST(Fleet, SpaceEqualsTheMaskBasedSpace) {
  std::mt19937_64 rng(181);
  for (int trial = 0; trial < 40; ++trial) {
    const Problem pb = testing::SmallRandomInstance(rng, 1 + trial % 14, 1 + trial % 7, 1 + trial % 5, false,
                                                    trial % 3 == 0);
    ExpectSameSpace(pb);
  }
  ExpectSameSpace(MotivatingExample());
}

TEST(Fleet, SameChoicesAsGreedySolverOnSmallRandomInstances) {
  // 4 capabilities (test_helpers), robots 2..21, tasks 1..12, k 1..5, a third with random Cost.
  std::mt19937_64 rng(1812);
  int compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Problem pb = testing::SmallRandomInstance(rng, 2 + trial % 20, 1 + (trial * 7) % 12, 1 + trial % 5,
                                                    false, trial % 3 == 1);
    compared += ExpectSameChoices(pb, trial);
  }
  EXPECT_EQ(compared, 900);
}

TEST(Fleet, SameChoicesAsGreedySolverInTheSettingsOfSection73) {
  // The generator of alloc_bench (7 capabilities, U[0, 8], rewards U[100, 200], Cost = 4n) at
  // the sizes of the scale bench that today's code still holds, fewer tasks to keep it short.
  const int sizes[][3] = {{20, 20, 3}, {30, 30, 3}, {40, 15, 3}, {20, 10, 5}, {60, 8, 2}, {64, 6, 3}};
  int trial = 0;
  for (const auto& s : sizes) {
    for (int seed = 0; seed < 4; ++seed, ++trial) {
      std::mt19937_64 rng(20120 + 97 * trial);
      RandomInstanceSpec spec;
      spec.robots = s[0];
      spec.tasks = s[1];
      spec.max_coalition_size = s[2];
      spec.random_cost = seed % 2 == 1;
      ExpectSameChoices(GenerateRandomInstance(spec, rng), trial);
    }
  }
}

TEST(Fleet, SameChoicesOnInstancesFullOfTies) {
  // Sec. 7.3.1: robots with one capability of value 1, equal rewards by type: many exact ties.
  std::mt19937_64 rng(731);
  int trial = 0;
  for (int common = 2; common <= 16; common += 2) {
    for (int tasks = 2; tasks <= 8; tasks += 3) ExpectSameChoices(GenerateLimitedCapabilityInstance(common, tasks, rng), trial++);
  }
  ExpectSameChoices(MotivatingExample(), trial++);
  // Identical robots and tasks: every coalition of a size ties, every task ties.
  for (const double cost : {0.0, 1.0}) {
    Problem pb;
    pb.capability_costs = {0.0, 0.5};
    pb.max_coalition_size = 3;
    pb.coordination_cost_per_robot = cost;
    for (int i = 0; i < 9; ++i) pb.robots.push_back(Robot{"r" + std::to_string(i), {1.0, 1.0}});
    for (int l = 0; l < 5; ++l) pb.tasks.push_back(Task{"t" + std::to_string(l), {2.0, 1.0}, 10.0});
    pb.Validate();
    ExpectSameChoices(pb, trial++);
  }
  // Explicit coordination costs for some pairs.
  Problem pb = testing::SmallRandomInstance(rng, 8, 4, 3, false);
  pb.coordination_costs.push_back(CoordinationCostEntry{0, {0, 1}, 0.0});
  pb.coordination_costs.push_back(CoordinationCostEntry{1, {2, 5, 7}, 1.0});
  pb.coordination_costs.push_back(CoordinationCostEntry{2, {3}, 50.0});
  pb.Validate();
  ExpectSameChoices(pb, trial++);
}

/// The greedy loop of greedy.cpp written out plainly on the fleet space's data: each step scores
/// every remaining assignment afresh (Eq. 5.23-5.24 with sums over the remaining assignments in
/// (task, coalition) order) and takes the first within the tolerance of the best.
std::vector<FleetChoice> ReferenceGreedy(const FleetSpace& space, Method method) {
  const Problem& pb = space.problem();
  const int nr = pb.num_robots();
  const int nt = pb.num_tasks();
  struct Item {
    int task, coalition;
    double u;
  };
  std::vector<Item> remaining;
  for (int l = 0; l < nt; ++l) {
    for (std::size_t i = 0; i < space.task_coalitions(l).size(); ++i) {
      remaining.push_back(Item{l, static_cast<int>(space.task_coalitions(l)[i]), space.task_utilities(l)[i]});
    }
  }
  std::vector<FleetChoice> chosen;
  while (!remaining.empty()) {
    std::vector<double> expected(nr, 0.0);
    if (method == Method::kResourceCentricApprox) {
      std::vector<int> n_task(nt, 0), n_rt(static_cast<std::size_t>(nr) * nt, 0);
      std::vector<double> su(static_cast<std::size_t>(nr) * nt, 0.0);
      for (const Item& it : remaining) {
        ++n_task[it.task];
        for (int j = 0; j < space.coalition_size(it.coalition); ++j) {
          const std::size_t idx = static_cast<std::size_t>(space.members(it.coalition)[j]) * nt + it.task;
          ++n_rt[idx];
          su[idx] += it.u;
        }
      }
      for (int i = 0; i < nr; ++i) {
        double num = 0.0;
        long den = 0;
        for (int l = 0; l < nt; ++l) {
          const std::size_t idx = static_cast<std::size_t>(i) * nt + l;
          if (n_rt[idx] == 0) continue;
          num += static_cast<double>(n_rt[idx]) / n_task[l] * su[idx];
          den += n_rt[idx];
        }
        expected[i] = den > 0 ? num / static_cast<double>(den) : 0.0;
      }
    }
    std::vector<double> scores;
    for (const Item& it : remaining) {
      const int size = space.coalition_size(it.coalition);
      if (method == Method::kAverageUtility) {
        scores.push_back(it.u / size);
      } else if (method == Method::kMaxUtility) {
        scores.push_back(it.u);
      } else {
        double loss = 0.0;
        for (int j = 0; j < size; ++j) loss += expected[space.members(it.coalition)[j]];
        scores.push_back(it.u - loss);
      }
    }
    const double best = *std::max_element(scores.begin(), scores.end());
    const double threshold = best - kTieTolerance * (1.0 + std::abs(best));
    std::size_t pick = 0;
    while (scores[pick] < threshold) ++pick;
    const Item c = remaining[pick];
    chosen.push_back(FleetChoice{c.task, c.coalition});
    auto conflicts = [&](const Item& it) {
      if (it.task == c.task) return true;
      for (int a = 0; a < space.coalition_size(it.coalition); ++a) {
        for (int b = 0; b < space.coalition_size(c.coalition); ++b) {
          if (space.members(it.coalition)[a] == space.members(c.coalition)[b]) return true;
        }
      }
      return false;
    };
    remaining.erase(std::remove_if(remaining.begin(), remaining.end(), conflicts), remaining.end());
  }
  return chosen;
}

TEST(Fleet, BeyondSixtyFourRobotsSameChoicesAsThePlainGreedyLoop) {
  std::mt19937_64 rng(6465);
  int trial = 0;
  for (const int robots : {65, 80, 100, 130}) {
    for (int seed = 0; seed < 3; ++seed, ++trial) {
      RandomInstanceSpec spec;
      spec.robots = robots;
      spec.tasks = 6 + seed * 2;
      spec.capabilities = 5;
      spec.max_coalition_size = 2;
      spec.random_cost = seed == 1;
      Problem pb = GenerateRandomInstance(spec, rng);
      if (seed == 2) {  // explicit costs naming robots above 63
        pb.coordination_costs.push_back(CoordinationCostEntry{0, {robots - 2, robots - 1}, 0.5});
        pb.coordination_costs.push_back(CoordinationCostEntry{1, {3, 64}, 0.0});
        pb.Validate();
        const std::uint16_t pair[] = {static_cast<std::uint16_t>(robots - 2), static_cast<std::uint16_t>(robots - 1)};
        EXPECT_EQ(pb.CoordinationCost(pair, 2, 0), 0.5);
      }
      EXPECT_THROW(AssignmentSpace{pb}, std::length_error);
      const FleetSpace space(pb);
      for (const Method m : kFleetMethods) {
        const FleetResult r = RunFleetGreedy(space, m);
        EXPECT_TRUE(r.chosen == ReferenceGreedy(space, m)) << Describe(pb, m, trial);
        const Allocation a = SolveFleetGreedy(space, m);
        EXPECT_EQ(CheckAllocation(pb, a), "") << Describe(pb, m, trial);
        EXPECT_FALSE(a.assignments.empty());
      }
    }
  }
}

TEST(Fleet, WideRandomCostsAreDeterministicAndDifferPerCoalition) {
  RandomInstanceSpec spec;
  spec.robots = 90;
  spec.tasks = 2;
  spec.random_cost = true;
  std::mt19937_64 rng(3);
  const Problem pb = GenerateRandomInstance(spec, rng);
  const std::uint16_t a[] = {10, 70}, b[] = {10, 71}, lo[] = {10, 20};
  EXPECT_EQ(pb.CoordinationCost(a, 2, 0), pb.CoordinationCost(a, 2, 0));
  EXPECT_NE(pb.CoordinationCost(a, 2, 0), pb.CoordinationCost(b, 2, 0));
  // Below 64 the member-list cost is the mask cost.
  EXPECT_EQ(pb.CoordinationCost(lo, 2, 1), pb.CoordinationCost((1ULL << 10) | (1ULL << 20), 2, 1));
  EXPECT_GE(pb.CoordinationCost(a, 2, 0), 0.0);
  EXPECT_LT(pb.CoordinationCost(a, 2, 0), 2 * spec.cost_per_robot);
}

TEST(Fleet, IdOfIsTheLexicographicRank) {
  RandomInstanceSpec spec;
  spec.robots = 9;
  spec.tasks = 1;
  spec.max_coalition_size = 4;
  std::mt19937_64 rng(5);
  const FleetSpace space(GenerateRandomInstance(spec, rng));
  for (int c = 0; c < space.num_coalitions(); ++c) EXPECT_EQ(space.IdOf(space.members(c), space.coalition_size(c)), c);
}

TEST(Fleet, CbcOptimumEqualsTheMaskBasedOptimum) {
  std::mt19937_64 rng(5150);
  for (int trial = 0; trial < 25; ++trial) {
    const Problem pb = testing::SmallRandomInstance(rng, 3 + trial % 10, 2 + trial % 6, 1 + trial % 4, false, trial % 2 == 0);
    const AssignmentSpace old_space(pb);
    const FleetSpace fleet(pb);
    const OptimumResult a = SolveOptimum(old_space, false);
    const FleetOptimumResult b = SolveFleetOptimum(fleet);
    EXPECT_TRUE(a.proven_optimal && b.proven_optimal) << trial;
    EXPECT_EQ(a.columns, b.columns) << trial;  // the same dominance pruning
    EXPECT_NEAR(a.allocation.total_utility, b.allocation.total_utility, 1e-6) << trial;
    EXPECT_EQ(CheckAllocation(pb, b.allocation), "") << trial;
    EXPECT_NEAR(b.allocation.total_utility, testing::RecomputeUtility(pb, b.allocation, false), 1e-9);
  }
  // Beyond 64 robots: at least every greedy, at most its bound.
  RandomInstanceSpec spec;
  spec.robots = 90;
  spec.tasks = 12;
  spec.max_coalition_size = 2;
  const Problem pb = GenerateRandomInstance(spec, rng);
  const FleetSpace space(pb);
  const FleetOptimumResult opt = SolveFleetOptimum(space, 30.0);
  EXPECT_EQ(CheckAllocation(pb, opt.allocation), "");
  for (const Method m : kFleetMethods) EXPECT_GE(opt.allocation.total_utility + 1e-9, SolveFleetGreedy(space, m).total_utility);
  EXPECT_LE(opt.allocation.total_utility, opt.bound + 1e-6);
}

TEST(Fleet, RejectsTheMethodsItDoesNotRun) {
  const Problem pb = MotivatingExample();
  const FleetSpace space(pb);
  EXPECT_THROW(RunFleetGreedy(space, Method::kResourceCentric), std::invalid_argument);
  EXPECT_THROW(RunFleetGreedy(space, Method::kResourceCentricOracle), std::invalid_argument);
}

// ---- Bad input: too large to hold (issue 18) ----------------------------------------------

TEST(MemoryGuard, GeneratorStopsWithTheEstimatedSize) {
  RandomInstanceSpec spec;
  spec.robots = 2'000'000'000;
  spec.tasks = 100;
  std::mt19937_64 rng(1);
  try {
    GenerateRandomInstance(spec, rng);
    FAIL() << "no error";
  } catch (const MemoryLimitError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("2000000000 robots"), std::string::npos) << what;
    EXPECT_NE(what.find("needs an estimated"), std::string::npos) << what;
    EXPECT_NE(what.find("GiB"), std::string::npos) << what;
    EXPECT_NE(what.find("memory budget"), std::string::npos) << what;
  }
  // Dependencies grow as |T|^2: 1e6 tasks with dependencies do not fit 1 GiB.
  RandomInstanceSpec deps;
  deps.tasks = 1'000'000;
  deps.dependencies = true;
  deps.memory_budget = std::size_t{1} << 30;
  EXPECT_THROW(GenerateRandomInstance(deps, rng), MemoryLimitError);
  RandomInstanceSpec bad;
  bad.robots = -1;
  EXPECT_THROW(GenerateRandomInstance(bad, rng), std::invalid_argument);
  // Within the budget it still draws the instance.
  RandomInstanceSpec ok;
  ok.memory_budget = std::size_t{1} << 20;
  EXPECT_EQ(GenerateRandomInstance(ok, rng).num_robots(), 10);
}

TEST(MemoryGuard, SpacesStopWithTheEstimatedSize) {
  RandomInstanceSpec spec;
  spec.robots = 100;
  spec.tasks = 100;
  spec.max_coalition_size = 3;
  spec.task_requirement_max = 0.0;  // every coalition does every task: 16.7 M pairs
  std::mt19937_64 rng(2);
  const Problem pb = GenerateRandomInstance(spec, rng);
  // The coalition tables (166 750 coalitions, ~5 MB) fit 16 MiB, the assignments do not.
  try {
    const FleetSpace space(pb, std::size_t{16} << 20);
    FAIL() << "no error";
  } catch (const MemoryLimitError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("166750 coalitions"), std::string::npos) << what;
    EXPECT_NE(what.find("needs an estimated"), std::string::npos) << what;
    EXPECT_NE(what.find("16.0 MiB"), std::string::npos) << what;
  }
  EXPECT_THROW(FleetSpace(pb, std::size_t{1} << 20), MemoryLimitError);  // the tables alone
  EXPECT_GT(FleetSpace::EstimateBytes(pb), 16.6e6 * 12);

  spec.robots = 60;
  spec.tasks = 50;
  std::mt19937_64 rng2(3);
  const Problem pb60 = GenerateRandomInstance(spec, rng2);
  EXPECT_THROW(AssignmentSpace(pb60, 20'000'000, std::size_t{8} << 20), MemoryLimitError);
  // 64 robots and k = 6: 83 M coalitions, under the count limit, but not in 1 GiB.
  spec.robots = 64;
  spec.tasks = 2;
  spec.max_coalition_size = 6;
  const Problem pb64 = GenerateRandomInstance(spec, rng2);
  try {
    const AssignmentSpace space(pb64, 100'000'000, std::size_t{1} << 30);
    FAIL() << "no error";
  } catch (const MemoryLimitError& e) {
    EXPECT_NE(std::string(e.what()).find("coalition table"), std::string::npos) << e.what();
  }
}

TEST(MemoryGuard, DefaultBudgetFollowsTheEnvironment) {
  EXPECT_GT(DefaultMemoryBudget(), std::size_t{0});
  ::setenv("IQ_ALLOC_MEMORY_BUDGET_MIB", "3", 1);
  EXPECT_EQ(DefaultMemoryBudget(), std::size_t{3} << 20);
  ::unsetenv("IQ_ALLOC_MEMORY_BUDGET_MIB");
  EXPECT_EQ(FormatBytes(1536.0 * 1024 * 1024), "1.50 GiB");
}

}  // namespace
}  // namespace iq::alloc
