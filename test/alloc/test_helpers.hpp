#pragma once
// Helpers shared by the allocation tests: independent recomputation of utilities and checks.

#include <random>
#include <vector>

#include "iq/alloc/allocation.hpp"
#include "iq/alloc/generators.hpp"
#include "iq/alloc/problem.hpp"

namespace iq::alloc::testing {

/// The objective of `allocation` recomputed from the problem data alone (Sec. 5.1, 5.4.3),
/// without AssignmentSpace or DependencyModel.
double RecomputeUtility(const Problem& problem, const Allocation& allocation, bool td);

/// A small random instance (7.3 settings scaled down) for property tests.
Problem SmallRandomInstance(std::mt19937_64& rng, int robots, int tasks, int k, bool deps,
                            bool random_cost = false);

}  // namespace iq::alloc::testing
