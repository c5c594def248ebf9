#pragma once
/// @file
/// The four greedy heuristics of Zhang 2012, Ch. 5, for ST-MR-IA: AverageUtility (5.2.1),
/// MaxUtility (5.2.2), ResourceCentric (Eq. 5.8, Alg. 8) and ResourceCentricApprox (Eq. 5.23,
/// 5.24, Alg. 9), plus the plain Alg. 8 implementation of ResourceCentric kept as a test oracle.
///
/// All of them run the same loop: score every remaining assignment, take the best, remove every
/// assignment that conflicts with it (Def. 5.3.1), until none remains. Ties: among scores within
/// kTieTolerance of the best, the assignment with the smallest index in the AssignmentSpace wins,
/// i.e. the lowest task index, then the lexicographically smallest sorted coalition.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "iq/alloc/assignment_space.hpp"

namespace iq::alloc {

/// The greedy criteria.
enum class Method {
  kAverageUtility,          ///< max U(m) / |c| (Sec. 5.2.1)
  kMaxUtility,              ///< max U(m) (Sec. 5.2.2)
  kResourceCentric,         ///< max rho (Eq. 5.8), fast exact implementation
  kResourceCentricOracle,   ///< max rho (Eq. 5.8), the O(|M|^2)-per-step Alg. 8 (test oracle)
  kResourceCentricApprox,   ///< max rho-hat (Eq. 5.23, 5.24, Alg. 9)
};

/// "au", "mu", "rc", "rc-oracle", "rca".
std::string MethodName(Method method);
/// Parses MethodName's output; nullopt for anything else.
std::optional<Method> ParseMethod(const std::string& name);

/// Relative tolerance under which two scores count as equal: |a - b| <= kTieTolerance * (1 + |a|).
inline constexpr double kTieTolerance = 1e-9;

/// What one greedy step saw, for tests of the theory (Theorem 5.3.3).
struct GreedyStep {
  const std::vector<int>* remaining{nullptr};  ///< assignment indices in (R_lambda, T_lambda)
  const std::vector<double>* scores{nullptr};  ///< the score of each, same order
  int chosen{-1};                              ///< the assignment index taken
};

/// The outcome of a greedy run: the chosen assignments in the order they were taken, with the
/// score each had when it was taken.
struct GreedyResult {
  std::vector<int> chosen;
  std::vector<double> scores;
};

/// Runs the heuristics on an AssignmentSpace. Holds the scratch arrays of the fast
/// ResourceCentric so that repeated runs on sub-problems (Algorithm 10) allocate nothing.
class GreedySolver {
 public:
  /// Keeps a reference to `space`, which must outlive the solver. O(1); the scratch arrays of
  /// ResourceCentric (O(|C| (|T| + 1))) are allocated on its first run.
  explicit GreedySolver(const AssignmentSpace& space);

  /// Runs `method` on the sub-problem made of the assignments `candidates` (indices into the
  /// space, ascending). `on_step`, if set, is called at every step before the choice is removed.
  /// Complexity, with M the candidates and k the largest coalition:
  ///   AverageUtility, MaxUtility: O(min(|R|, |T|) |M|)  (Table 5.1 has O(min(|R|,|T|)|T||C|));
  ///   ResourceCentric (fast):     O(min(|R|, |T|) |M| 2^k), exact;
  ///   ResourceCentric (oracle):   O(min(|R|, |T|) |M|^2)  (Sec. 5.3.4);
  ///   ResourceCentricApprox:      O(min(|R|, |T|) (|M| k + |R||T|)).
  GreedyResult Run(Method method, const std::vector<int>& candidates,
                   const std::function<void(const GreedyStep&)>& on_step = {});

  /// Runs `method` on the whole space.
  GreedyResult Run(Method method, const std::function<void(const GreedyStep&)>& on_step = {});

  /// Scores every assignment in `remaining` by `method` in the sub-problem they form, without
  /// choosing: U/|c|, U, rho or rho-hat. Same cost as one greedy step.
  std::vector<double> Score(Method method, const std::vector<int>& remaining);

 private:
  /// rho of Eq. 5.8 for every assignment in `remaining`, by inclusion-exclusion over the
  /// non-empty subsets S of each coalition c: the sum over the assignments conflicting with
  /// m = (c, t) of f is
  ///   F_t + sum_{S subset c} (-1)^{|S|+1} (F[S] - F_t[S]),
  /// where F[S] sums f over the remaining assignments whose coalition contains S, F_t[S] does the
  /// same over those of task t and F_t over all of task t. Used with f = 1 for |M_jl(lambda)| and
  /// f = U/|M_jl(lambda)| for the subtraction term. The all-task terms are built once per
  /// remaining coalition, the per-task ones once per assignment, all from scratch each step:
  /// O(|M| 2^k) per step, exact.
  void RhoExact(const std::vector<int>& remaining, std::vector<double>& rho);
  void RhoOracle(const std::vector<int>& remaining, std::vector<double>& rho) const;
  void RhoApprox(const std::vector<int>& remaining, std::vector<double>& rho);
  void EnsureScratch();

  const AssignmentSpace* space_;
  // Scratch of the fast ResourceCentric, indexed by coalition id (the subsets of a coalition are
  // coalitions too); all zero between steps.
  bool scratch_ready_{false};
  std::vector<int> count_all_;        ///< N[S]: remaining assignments whose coalition contains S
  std::vector<double> sum_all_;       ///< F[S]
  std::vector<int> count_task_;       ///< N_t[S] of the task being processed (one task at a time)
  std::vector<double> sum_task_;      ///< F_t[S] of the task being processed
  std::vector<int> coalition_n_;      ///< remaining assignments of a coalition
  std::vector<double> coalition_w_;   ///< sum of f over the remaining assignments of a coalition
  std::vector<double> coalition_q_;   ///< the all-task inclusion-exclusion term of a coalition
  std::vector<int> coalitions_;       ///< the coalitions of the remaining assignments
  // The remaining assignments of the step, flat.
  std::vector<int> coal_;             ///< coalition id
  std::vector<double> util_;          ///< U
  std::vector<double> w_;             ///< f = U / |M_jl| of each remaining assignment
};

}  // namespace iq::alloc
