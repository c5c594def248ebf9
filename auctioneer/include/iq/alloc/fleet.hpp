#pragma once
/// @file
/// Allocation at fleet size (issue 18): AverageUtility, MaxUtility and ResourceCentricApprox on
/// teams beyond the 64 robots of the mask-based AssignmentSpace (e.g. 100 robots x 100 tasks,
/// k = 3: 166 750 coalitions, 16.7 M coalition-task pairs), choosing the same assignments as
/// GreedySolver does on the instances both can hold (test/alloc/fleet_test.cpp checks it).
///
/// What it avoids, against AssignmentSpace + GreedySolver:
///  - compact encoding: a coalition is its sorted members (16-bit) and its id in the same
///    lexicographic order as CoalitionTable; an assignment is (coalition id, U) in the list of its
///    task, 12 bytes instead of 32; which tasks a coalition does is a bitset per coalition;
///  - no rescoring of the whole space per step: removing a chosen assignment's conflicts walks
///    only the coalitions of its robots (an index robot -> coalitions), and for RCA updates the
///    counts |M_l|, |M_il| and utility sums SU_il of Eq. 5.23 in place, so E(r_i) (Eq. 5.24) costs
///    O(|R||T|) per step instead of a pass over M;
///  - bounded search for the best assignment: tasks are visited by decreasing upper bound on their
///    best score (AU/MU: the best score found when the task was last scanned, which can only fall;
///    RCA: max U of the task minus the smallest E(r_i) of a remaining robot) and the search stops
///    at the first task whose bound is below the tie threshold of the best score found so far.
///
/// Same choices: the enumeration order, the utilities, the scores of AU and MU and the tie rule
/// (among scores within kTieTolerance of the best, the lowest task, then the lexicographically
/// smallest coalition) are those of greedy.hpp, bit for bit. For RCA the first step is bit for bit
/// too; later the sums SU_il are updated by subtraction in double-double arithmetic (error about
/// 1e-30 relative) where GreedySolver sums the remaining terms afresh in double (error up to about
/// |M_il| 1e-16 relative), so a choice could differ only if a score fell within that rounding of
/// the edge of the tie window, 1e-9 (1 + |best|) below the best.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "iq/alloc/allocation.hpp"
#include "iq/alloc/greedy.hpp"
#include "iq/alloc/problem.hpp"

namespace iq::alloc {

/// Coalitions of 1..k robots (ids in the lexicographic order of CoalitionTable) and, per task,
/// the coalitions that satisfy it with positive utility (the assignment space M).
class FleetSpace {
 public:
  /// Enumerates C depth first with running capability sums (the additions of AssignmentSpace, in
  /// its order) and tests every task against every coalition: O(|C| |T| H) time. Memory: about
  /// |C| (4k + 8 ceil(|T| / 64) + 1) bytes for the coalitions and 12 |M| for the assignments.
  /// Throws MemoryLimitError (a std::length_error) with the estimated size before the coalition
  /// tables, or while the assignments are found, would pass `memory_budget` bytes (0: the
  /// default of memory.hpp); std::length_error when a coalition id would not fit in 32 bits.
  explicit FleetSpace(const Problem& problem, std::size_t memory_budget = 0);

  /// An upper bound of the bytes the space of `problem` needs (all |C| |T| pairs feasible).
  static double EstimateBytes(const Problem& problem);

  const Problem& problem() const { return *problem_; }
  int k() const { return k_; }
  int num_coalitions() const { return static_cast<int>(sizes_.size()); }
  int coalition_size(int c) const { return sizes_[c]; }
  /// The sorted robot indices of coalition c (coalition_size(c) of them).
  const std::uint16_t* members(int c) const { return members_.data() + static_cast<std::size_t>(c) * k_; }
  /// |M|.
  std::size_t size() const { return size_; }
  /// Task l's assignments, by increasing coalition id: coalition ids and U(c, l).
  const std::vector<std::uint32_t>& task_coalitions(int l) const { return task_coalitions_[l]; }
  const std::vector<double>& task_utilities(int l) const { return task_utilities_[l]; }
  /// Whether (c, l) is in M.
  bool Contains(int c, int l) const {
    return (does_[static_cast<std::size_t>(c) * words_ + (l >> 6)] >> (l & 63)) & 1U;
  }
  /// The task bitset of coalition c: ceil(|T| / 64) words, bit l set when (c, l) is in M.
  const std::uint64_t* tasks_of(int c) const { return does_.data() + static_cast<std::size_t>(c) * words_; }
  int task_words() const { return words_; }
  /// The ids of the coalitions containing robot r, increasing.
  const std::uint32_t* robot_coalitions_begin(int r) const { return robot_coalitions_.data() + robot_begin_[r]; }
  const std::uint32_t* robot_coalitions_end(int r) const { return robot_coalitions_.data() + robot_begin_[r + 1]; }
  /// The id of the coalition of the `size` sorted robot indices at `members` (1 <= size <= k):
  /// its lexicographic rank, O(size) with a table of prefix counts.
  int IdOf(const std::uint16_t* members, int size) const;
  /// U(c, l) computed as during the enumeration (the same double), whether or not (c, l) is in M.
  double Utility(int c, int l) const;
  /// Bytes held.
  std::size_t bytes() const;

 private:
  const Problem* problem_;
  int k_{0};
  int words_{0};
  std::size_t size_{0};
  std::vector<double> base_;  ///< V[l] - sum_h P_l[h] W[h]
  int n_{0};
  /// prefix_[level * (n + 1) + x]: coalitions in the blocks of the elements below x at depth level.
  std::vector<std::int64_t> prefix_;
  std::vector<std::uint8_t> sizes_;
  std::vector<std::uint16_t> members_;  ///< k slots per coalition
  std::vector<std::uint64_t> does_;
  std::vector<std::size_t> robot_begin_;
  std::vector<std::uint32_t> robot_coalitions_;
  std::vector<std::vector<std::uint32_t>> task_coalitions_;
  std::vector<std::vector<double>> task_utilities_;
};

/// A chosen assignment of the fleet greedy: task index and coalition id.
struct FleetChoice {
  int task{-1};
  int coalition{-1};
  bool operator==(const FleetChoice& o) const { return task == o.task && coalition == o.coalition; }
};

/// The outcome of a fleet greedy run: the choices in the order taken, the score of each when it
/// was taken, and how much work the bounded search did.
struct FleetResult {
  std::vector<FleetChoice> chosen;
  std::vector<double> scores;
  long scanned{0};  ///< assignments scored over all steps
};

/// AverageUtility, MaxUtility or ResourceCentricApprox on a FleetSpace (std::invalid_argument
/// for the other methods). O(|M| k) for all removals, plus per step O(|R||T| + |T| log |T|) and
/// the assignments of the tasks whose bound reaches the tie threshold (all of them in the worst
/// case, as GreedySolver). Memory: a copy of the assignment lists (12 |M| bytes), and for RCA
/// 20 |R||T| bytes of counts and sums.
FleetResult RunFleetGreedy(const FleetSpace& space, Method method);

/// RunFleetGreedy as an Allocation (ST-MR-IA objective; dependencies ignored).
Allocation SolveFleetGreedy(const FleetSpace& space, Method method);

/// The exact ST-MR-IA optimum of a FleetSpace by CBC: the set-packing model of SolveOptimum
/// (optimum.hpp) with td = false, over the assignments no proper sub-coalition does at least as
/// well (same pruning). For any number of robots. Defined in optimum.cpp.
struct FleetOptimumResult {
  Allocation allocation;
  bool proven_optimal{false};
  double bound{0.0};
  int columns{0};
};
FleetOptimumResult SolveFleetOptimum(const FleetSpace& space, double time_limit_seconds = 0.0);

}  // namespace iq::alloc
