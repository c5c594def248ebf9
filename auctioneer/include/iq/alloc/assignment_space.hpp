#pragma once
/// @file
/// The set C of coalitions of size at most k and the set M of feasible assignments m_jl with
/// positive utility (Sec. 5.1), enumerated once per problem and shared by every method.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "iq/alloc/problem.hpp"

namespace iq::alloc {

/// Every coalition of 1..k robots, numbered in lexicographic order of its sorted robot indices
/// (depth-first: [0], [0,1], [0,1,2], ..., [0,2], ...). That order is the tie-breaking order of
/// the issue: a smaller coalition id is a lexicographically smaller coalition.
class CoalitionTable {
 public:
  /// Enumerates sum_{s<=k} C(n, s) coalitions. O(|C| k).
  CoalitionTable(int num_robots, int k);

  int size() const { return static_cast<int>(masks_.size()); }
  std::uint64_t mask(int c) const { return masks_[c]; }
  int coalition_size(int c) const { return static_cast<int>(member_begin_[c + 1] - member_begin_[c]); }
  /// The sorted robot indices of coalition c.
  const int* members_begin(int c) const { return members_.data() + member_begin_[c]; }
  const int* members_end(int c) const { return members_.data() + member_begin_[c + 1]; }
  /// The id of the coalition with this mask, or -1.
  int IdOf(std::uint64_t mask) const;
  /// The id of a valid coalition mask (1..k robots, all below n) from its lexicographic rank,
  /// without a lookup: O(|mask|) with a table of prefix counts. Equals IdOf for valid masks.
  int RankOf(std::uint64_t mask) const;

  /// Builds, for every coalition, the ids of its non-empty subsets, those of odd size (sign +1 in
  /// inclusion-exclusion) first, then those of even size (sign -1). Idempotent.
  /// O(sum_c 2^|c|) time and memory.
  void BuildSubsets() const;
  bool has_subsets() const { return !subset_begin_.empty(); }
  const int* subsets_begin(int c) const { return subset_ids_.data() + subset_begin_[c]; }
  /// End of the odd-size subsets, start of the even-size ones.
  const int* subsets_split(int c) const { return subset_ids_.data() + subset_split_[c]; }
  const int* subsets_end(int c) const { return subset_ids_.data() + subset_begin_[c + 1]; }
  /// Number of non-empty subsets of c, 2^|c| - 1.
  int num_subsets(int c) const { return static_cast<int>(subset_begin_[c + 1] - subset_begin_[c]); }

 private:
  std::vector<std::uint64_t> masks_;
  std::vector<std::size_t> member_begin_;
  std::vector<int> members_;
  std::unordered_map<std::uint64_t, int> id_of_;
  int n_{0};
  int k_{0};
  /// prefix_[level * (n + 1) + x]: the number of coalitions in the blocks of the elements below x
  /// at depth `level` (each block: the list ending there and all its extensions).
  std::vector<int> prefix_;
  mutable std::vector<std::size_t> subset_begin_;
  mutable std::vector<int> subset_ids_;
  mutable std::vector<std::size_t> subset_split_;
};

/// One feasible assignment m_jl = (c_j -> t_l) with U(m_jl) > 0 under the base rewards.
struct Assignment {
  int task{-1};
  int coalition{-1};     ///< id in the CoalitionTable
  std::uint64_t mask{0}; ///< robot mask of the coalition
  int size{0};           ///< |c_j|
  double utility{0.0};   ///< U(m_jl) of Sec. 5.1 with the base reward V[l]
};

/// The assignment space M of a problem, sorted by (task index, coalition id): an assignment with
/// a smaller index wins every tie, which is the tie-breaking rule of every method.
class AssignmentSpace {
 public:
  /// Enumerates C (depth first, accumulating capability sums) and tests every task against
  /// every coalition. O(|C| (H + |T| H)). Throws std::length_error if the problem has more than
  /// kMaxRobots robots (use FleetSpace) or |C| exceeds max_coalitions, and MemoryLimitError (a
  /// std::length_error) when the coalition table, or the assignments as they are found, would
  /// exceed `memory_budget` bytes (0: DefaultMemoryBudget()).
  explicit AssignmentSpace(const Problem& problem, std::size_t max_coalitions = 20'000'000,
                           std::size_t memory_budget = 0);

  const Problem& problem() const { return *problem_; }
  const CoalitionTable& coalitions() const { return coalitions_; }
  const std::vector<Assignment>& assignments() const { return assignments_; }
  int size() const { return static_cast<int>(assignments_.size()); }
  const Assignment& operator[](int m) const { return assignments_[m]; }
  /// Assignments of task l occupy [task_begin(l), task_begin(l + 1)).
  int task_begin(int task) const { return task_begin_[task]; }

 private:
  const Problem* problem_;
  CoalitionTable coalitions_;
  std::vector<Assignment> assignments_;
  std::vector<int> task_begin_;
};

/// Whether two assignments conflict (Def. 5.3.1): they share a robot or a task. O(1).
inline bool Conflicts(const Assignment& a, const Assignment& b) {
  return a.task == b.task || (a.mask & b.mask) != 0;
}

}  // namespace iq::alloc
