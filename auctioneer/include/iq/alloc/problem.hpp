#pragma once
/// @file
/// The ST-MR-IA problem of Zhang 2012, Sec. 5.1, and its extension with task dependencies,
/// ST-MR-IA-TD (Sec. 5.4.1), with the simplified reward rules of Sec. 5.4.3.

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace iq::alloc {

/// The largest team the mask-based AssignmentSpace handles: there a coalition is a 64-bit robot
/// mask. Larger teams use the FleetSpace of fleet.hpp (coalitions as member lists).
inline constexpr int kMaxRobots = 64;
/// The largest team a Problem may hold (FleetSpace stores robot indices as 16-bit numbers).
inline constexpr int kMaxFleetRobots = 65535;

/// Absolute tolerance of the capability test sum_i B_i[h] >= P_l[h] (Sec. 5.1), so that
/// capabilities written as decimals (0.1 + 0.2 against 0.3) behave as a reader expects.
inline constexpr double kCapabilityTolerance = 1e-9;

/// A robot r_i with its capability vector B_i of H non-negative reals (Sec. 5.1).
struct Robot {
  std::string id;
  std::vector<double> capabilities;  ///< B_i, one entry per capability h
};

/// A task t_l with its capability requirement P_l and its reward V[l] (Sec. 5.1).
struct Task {
  std::string id;
  std::vector<double> requirements;  ///< P_l, the instance file's "requires"
  double reward{0.0};                ///< V[l] > 0
};

/// A task dependency tau = (T, v_D) of task `task` (Sec. 5.4.1): when every task in `tasks` is
/// assigned (the dependency is satisfied), the reward of `task` is updated to `reward`.
/// Indices are positions in Problem::tasks.
struct Dependency {
  int task{-1};
  std::vector<int> tasks;
  double reward{0.0};
};

/// An explicit value of Cost(c, t) for one coalition-task pair (Sec. 5.1).
struct CoordinationCostEntry {
  int task{-1};
  std::vector<int> robots;  ///< indices into Problem::robots
  double cost{0.0};
};

/// Cost(c, t) drawn uniformly from [0, max_per_robot * |c|] per pair, as in Sec. 7.3.5. The
/// draw is a hash of (seed, task, coalition), so it is deterministic and needs no storage.
struct RandomCoordinationCost {
  std::uint64_t seed{0};
  double max_per_robot{4.0};
};

/// An ST-MR-IA(-TD) instance. Plain data; call Validate() after filling it in.
///
/// U(m_jl) = V[l] - sum_h P_l[h] W[h] - Cost(c_j, t_l) when c_j satisfies t_l (Sec. 5.1).
/// Cost(c, t) is, in this order of precedence: an entry of coordination_costs for the pair, a
/// random draw if random_cost is set, else coordination_cost_per_robot * |c| (the 4n of 7.3).
struct Problem {
  std::vector<Robot> robots;
  std::vector<Task> tasks;
  std::vector<double> capability_costs;  ///< W, one entry per capability
  int max_coalition_size{1};             ///< k
  double coordination_cost_per_robot{4.0};
  std::vector<CoordinationCostEntry> coordination_costs;
  std::optional<RandomCoordinationCost> random_cost;
  std::vector<Dependency> dependencies;  ///< Gamma; used only by the -TD formulation

  /// H, the number of capabilities.
  int num_capabilities() const { return static_cast<int>(capability_costs.size()); }
  int num_robots() const { return static_cast<int>(robots.size()); }
  int num_tasks() const { return static_cast<int>(tasks.size()); }
  /// min(k, |R|): the largest coalition that can exist.
  int effective_k() const;

  /// Checks every rule of the instance format (lengths, signs, k >= 1, indices in range, no
  /// self-dependency, no duplicate ids, the shared v_D^p / v_D^r of Sec. 5.4.3) and builds the
  /// Cost lookup. Throws std::invalid_argument whose message starts with the JSON path of the
  /// offending field ("/tasks/2/requires: ..."). O(|R|H + |T|H + |coordination_costs| k + |Gamma||T|).
  void Validate();

  /// sum_h P_l[h] W[h], the capability cost of task l. O(H).
  double CapabilityCost(int task) const;
  /// Cost(c, t) for the coalition with robot mask `mask` and `size` robots (all robots below
  /// kMaxRobots). O(1) expected.
  double CoordinationCost(std::uint64_t mask, int size, int task) const;
  /// Cost(c, t) for the coalition of the `size` sorted robot indices at `members`, any robot
  /// index. Equals the mask version when every member is below 64; beyond, the random draw hashes
  /// the members above 63 into the mask. O(size) expected.
  double CoordinationCost(const std::uint16_t* members, int size, int task) const;

 private:
  struct PairHash {
    std::size_t operator()(const std::pair<int, std::uint64_t>& p) const {
      return std::hash<std::uint64_t>()(p.second * 0x9E3779B97F4A7C15ULL ^
                                        static_cast<std::uint64_t>(p.first));
    }
  };
  std::unordered_map<std::pair<int, std::uint64_t>, double, PairHash> cost_lookup_;
  /// Entries of coordination_costs naming a robot above 63: "task:r1,r2,..." -> cost.
  std::unordered_map<std::string, double> wide_cost_lookup_;
};

/// The -TD reward rules of Sec. 5.4.3 for one task: Gamma_l splits into Gamma^p (v_D >= V[l])
/// sharing v_D^p and Gamma^r (v_D < V[l]) sharing v_D^r. With both kinds satisfied the reward
/// is v_D^r.
struct TaskDependencies {
  std::vector<int> precedence;   ///< indices into Problem::dependencies, Gamma^p
  std::vector<int> alternative;  ///< indices into Problem::dependencies, Gamma^r
  double vp{0.0};                ///< v_D^p (meaningful when precedence is not empty)
  double vr{0.0};                ///< v_D^r (meaningful when alternative is not empty)
};

/// The dependency structure of a validated problem, with the reward bookkeeping Algorithm 10
/// and the exact -TD optimum need.
class DependencyModel {
 public:
  /// O(|Gamma| * max |T_tau|).
  explicit DependencyModel(const Problem& problem);

  const TaskDependencies& of(int task) const { return per_task_[task]; }
  /// Whether `task` has at least one dependency.
  bool any() const { return any_; }

  /// The reward of `task` (assumed assigned) when exactly the tasks flagged in `assigned` are
  /// assigned, by the rules of Sec. 5.4.3. O(sum of its dependency sizes).
  double EffectiveReward(int task, const std::vector<char>& assigned) const;

  /// The change of the total reward when `task` joins `assigned`, minus V[task]: the influence
  /// of the newly satisfied dependencies (Alg. 10). `assigned` must not contain `task`; it is
  /// left unchanged. O(dependencies touching task).
  double Influence(int task, std::vector<char>& assigned) const;

 private:
  bool Satisfied(int dependency, const std::vector<char>& assigned) const;

  const Problem* problem_{nullptr};
  std::vector<TaskDependencies> per_task_;
  std::vector<std::vector<int>> dependents_;  ///< tasks whose dependencies mention this task
  bool any_{false};
};

}  // namespace iq::alloc
