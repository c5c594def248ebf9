#pragma once
/// @file
/// The JSON instance format of an ST-MR-IA(-TD) problem (see auctioneer/README.md):
///
///   { "robots": [{"id", "capabilities": [...]}], "tasks": [{"id", "requires": [...], "reward"}],
///     "capability_costs": [...], "max_coalition_size": k,
///     "coordination_cost_per_robot": 4.0,                      (optional, default 4.0)
///     "coordination_costs": [{"task", "robots": [...], "cost"}], (optional)
///     "random_coordination_costs": {"seed", "max_per_robot"},   (optional, Sec. 7.3.5)
///     "dependencies": [{"task", "tasks": [...], "reward"}] }    (optional)

#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "iq/alloc/problem.hpp"

namespace iq::alloc {

/// A malformed instance. what() reads "FILE: WHERE: PROBLEM", WHERE being a JSON path
/// ("/tasks/2/requires") or, for syntax errors, "line L, column C".
class InstanceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses and validates an instance held in `text`; `source` names it in error messages.
/// Throws InstanceError. O(size of the text + Problem::Validate).
Problem ParseProblem(const std::string& text, const std::string& source);

/// Reads, parses and validates the instance file at `path`. Throws InstanceError.
Problem LoadProblem(const std::string& path);

/// The instance as JSON, in the format ParseProblem reads (ids, not indices).
nlohmann::json ProblemToJson(const Problem& problem);

}  // namespace iq::alloc
