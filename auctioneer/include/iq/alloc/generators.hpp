#pragma once
/// @file
/// Instance generators: the simulation settings of Zhang 2012, Sec. 7.3 and 7.4, the motivating
/// example of Sec. 5.3.1 and the 3-Partition reduction of Theorem 5.4.1. Every draw comes from
/// the engine passed in.

#include <cstddef>
#include <random>
#include <vector>

#include "iq/alloc/problem.hpp"

namespace iq::alloc {

/// The random configuration of Sec. 7.3 (defaults) and the dependencies of Sec. 7.4.
struct RandomInstanceSpec {
  int robots{10};
  int tasks{10};
  int capabilities{7};
  int max_coalition_size{5};
  double presence_probability{0.5};  ///< a robot has / a task requires each capability
  double robot_capability_max{8.0};  ///< robot values uniform in [0, max] (7.21 uses 4 and 12)
  double task_requirement_max{8.0};
  double reward_min{100.0};
  double reward_max{200.0};
  double capability_cost_max{1.0};   ///< W uniform in [0, max]
  double cost_per_robot{4.0};        ///< Cost = 4n
  bool random_cost{false};           ///< Cost uniform in [0, 4n] (Sec. 7.3.5)
  bool dependencies{false};          ///< add Gamma as in Sec. 7.4
  double dependency_task_probability{0.2};
  double vr_min{0.0}, vr_max{100.0};    ///< v_D^r
  double vp_min{200.0}, vp_max{400.0};  ///< v_D^p
  std::size_t memory_budget{0};         ///< bytes the instance may take; 0: DefaultMemoryBudget()
};

/// An upper estimate of the bytes of the instance `spec` describes (robots, tasks, and the
/// expected dependency lists). O(1).
double EstimateInstanceBytes(const RandomInstanceSpec& spec);

/// Draws an instance by `spec`: capabilities present with probability p and valued uniformly;
/// with dependencies, |Gamma^p| and |Gamma^r| uniform in {0, 1, 2} per task, each other task in a
/// dependency with probability 0.2 (a dependency that came out empty is drawn again). O(|R|H +
/// |T|H + |T|^2). Throws std::invalid_argument for negative counts or k < 1, and MemoryLimitError
/// (a std::length_error, memory.hpp) with the estimated size, before drawing anything, when the
/// instance would not fit in spec.memory_budget.
Problem GenerateRandomInstance(const RandomInstanceSpec& spec, std::mt19937_64& rng);

/// Sec. 7.3.1: two limited capabilities held by two robots each, two common capabilities held
/// by `common_robots` robots, one capability (value 1) per robot, k = 3, W = 0, Cost = 4n. Tasks
/// of type A need both limited capabilities and one common one, reward in [110, 120]; type B need
/// one limited capability and both common ones, reward in [100, 110]. `tasks_per_type` of each.
Problem GenerateLimitedCapabilityInstance(int common_robots, int tasks_per_type, std::mt19937_64& rng);

/// The motivating example of Sec. 5.3.1: P1 = (1,1,1,0,0), P2 = (1,0,0,1,1), P3 = (0,1,0,1,1),
/// P4 = (0,0,1,1,1); robots r1, r2, r3 hold one of the first three capabilities, three robots
/// each hold capability 4 and 5; equal capability costs, Cost = 0, k = 3; t1 pays 101, the others 100.
Problem MotivatingExample();

/// The ST-MR-IA-TD instance of the proof of Theorem 5.4.1 for 3-Partition(S, M): a robot with a
/// 1-D capability e_j per element, M tasks requiring B = sum(S) / M with reward 1, W = 0,
/// Cost = 0, k = 3, and the dependency ({T - t_M}, M theta - (M - 1)) for t_M. Its optimum is
/// M theta when S has a 3-partition and at most M - 1 otherwise.
Problem ThreePartitionInstance(const std::vector<int>& elements, int num_sets, double theta);

}  // namespace iq::alloc
