#pragma once
/// @file
/// The memory budget of the allocation library: instance generators and assignment spaces
/// estimate what they will hold and stop with MemoryLimitError (a std::length_error) before
/// allocating more than the budget, instead of being killed by the out-of-memory killer.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace iq::alloc {

/// An instance or assignment space that would not fit in the memory budget. what() gives the
/// estimated size and the budget.
class MemoryLimitError : public std::length_error {
 public:
  using std::length_error::length_error;
};

/// The default budget in bytes: the environment variable IQ_ALLOC_MEMORY_BUDGET_MIB if set (a
/// positive number of MiB), otherwise 80 % of the memory available now (MemAvailable of
/// /proc/meminfo, and the free part of the cgroup v2 limit when one is set). Read on every call.
std::size_t DefaultMemoryBudget();

/// `budget` if non-zero, else DefaultMemoryBudget().
std::size_t ResolveMemoryBudget(std::size_t budget);

/// "1.50 GiB", "12.0 MiB", "800 B".
std::string FormatBytes(double bytes);

/// Throws MemoryLimitError "WHAT needs an estimated SIZE, more than the memory budget of BUDGET"
/// when `estimated_bytes` > `budget` (0: the default budget).
void CheckMemory(double estimated_bytes, std::size_t budget, const std::string& what);

}  // namespace iq::alloc
