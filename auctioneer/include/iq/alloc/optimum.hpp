#pragma once
/// @file
/// Exact optima of ST-MR-IA and ST-MR-IA-TD: a set-packing MILP solved by COIN-OR CBC, and an
/// exhaustive search used to check it on small instances.

#include <vector>

#include "iq/alloc/allocation.hpp"
#include "iq/alloc/assignment_space.hpp"

namespace iq::alloc {

/// Options of SolveOptimum.
struct OptimumOptions {
  double time_limit_seconds{0.0};  ///< 0: no limit
  bool dominance_pruning{true};    ///< drop m = (c, t) when a proper subset of c does t at least as well
};

/// What the MILP solver returned.
struct OptimumResult {
  Allocation allocation;        ///< the best solution found, evaluated like any other
  bool proven_optimal{false};   ///< CBC proved optimality
  double bound{0.0};            ///< the best upper bound on the objective CBC established
  int columns{0};               ///< assignment columns after dominance pruning
};

/// Keeps, for each task, only the assignments no proper sub-coalition does at least as well
/// (U(c', t) >= U(c, t) with c' strictly inside c). Some optimal solution uses only these, for
/// ST-MR-IA and for -TD alike, since the effective reward of a task does not depend on its
/// coalition. O(|C| k |T|).
std::vector<int> NonDominatedAssignments(const AssignmentSpace& space);

/// Solves the set-packing model of Eq. 5.1 and 5.2 with CBC: one binary x_m per assignment, one
/// row per robot (sum of x over assignments using it <= 1) and per task (<= 1). With td = true
/// it adds the reward updates of Sec. 5.4.3: for task t with y_t = sum of its x,
///   z_d <= y_s for every s in a Gamma^p dependency d,   p_t <= sum_d z_d,  p_t <= y_t,
///   p_t + q_t <= 1,   q_t >= y_t + sum_{s in d} y_s - |d| for every Gamma^r dependency d,
/// with objective sum_m U(m) x_m + (v_D^p - V) p_t - (V - v_D^r) q_t; z, p, q are continuous in
/// [0, 1] and integral at every integral x. NP-hard in general (Theorem 5.4.1 for -TD); the
/// solver's branch and bound is exponential in the worst case.
OptimumResult SolveOptimum(const AssignmentSpace& space, bool td, const OptimumOptions& options = {});

/// The optimum by depth-first search over the tasks (each unassigned or given a disjoint
/// remaining coalition). O(prod_l (|M_l| + 1)): for tests on small instances only.
Allocation ExhaustiveOptimum(const AssignmentSpace& space, bool td);

}  // namespace iq::alloc
