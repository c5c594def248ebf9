#pragma once
/// @file
/// Allocations (sets of chosen assignments), their evaluation under ST-MR-IA and ST-MR-IA-TD,
/// and Algorithm 10 of Zhang 2012 (Sec. 5.4.4) for task allocation with task dependencies.

#include <string>
#include <vector>

#include "iq/alloc/assignment_space.hpp"
#include "iq/alloc/greedy.hpp"
#include "iq/alloc/problem.hpp"

namespace iq::alloc {

/// A chosen assignment c -> t. `utility` is its share of the objective: U(m) of Sec. 5.1 for
/// ST-MR-IA; under -TD the reward in it is the effective reward of Sec. 5.4.3.
struct ChosenAssignment {
  int task{-1};
  std::vector<int> robots;  ///< sorted robot indices
  double utility{0.0};
};

/// A solution: the chosen assignments and the objective (Eq. 5.1, or its -TD version).
struct Allocation {
  std::vector<ChosenAssignment> assignments;
  double total_utility{0.0};
};

/// Builds an Allocation from assignment indices of `space` and evaluates it: under ST-MR-IA
/// (td = false) the sum of U; under -TD the sum of effective reward - sum_h P W - Cost.
/// O(|chosen| k + |Gamma| max|T_tau|).
Allocation MakeAllocation(const AssignmentSpace& space, const std::vector<int>& chosen, bool td);

/// Empty when `allocation` is a valid solution of `problem` (each robot and task used at most
/// once, every coalition satisfies its task and has at most k robots); otherwise a description
/// of the first violation. Does not look at utilities. O(|chosen| (k + H)).
std::string CheckAllocation(const Problem& problem, const Allocation& allocation);

/// Runs one heuristic on ST-MR-IA (dependencies ignored). See GreedySolver::Run for complexity.
Allocation SolveGreedy(const AssignmentSpace& space, Method method);

/// Algorithm 10 (Sec. 5.4.4) with `method` as the inner ST-MR-IA method.
///
/// At every step, for every remaining task t and for each candidate task set S in
/// {{t}} U {{t} U tau : tau in Gamma^p(t)} (restricted to remaining tasks; {t} alone lets tasks
/// without precedence dependencies be assigned, as in Shehory and Kraus), `method` is run on
/// (R_lambda, S). The quality measure of its assignments m_1..m_p (5.4.4, footnote 2) is
///   sum_i  score(m_i) + Delta_i / d(m_i),
/// where score is the method's greedy criterion evaluated in the whole remaining problem
/// (R_lambda, T_lambda) (U/|c|, U, rho or rho-hat), Delta_i is the change of total reward from
/// the dependencies newly satisfied by m_i given the earlier choices and m_1..m_{i-1}
/// (DependencyModel::Influence), and d(m) = |c| for AverageUtility (its measure is a utility per
/// robot), 1 otherwise. The set with the best quality is committed (ties: first task, then {t}
/// before the Gamma^p sets in file order). Ends when no candidate set gets an assignment.
/// Complexity per step: one scoring pass plus sum over the candidate sets of one run of the
/// method on that set, i.e. O(|T| (1 + max|Gamma^p|)) method runs on sub-problems.
Allocation SolveWithDependencies(const AssignmentSpace& space, Method method);

}  // namespace iq::alloc
