#pragma once
/// @file
/// The thin adapter between the auction and the allocation library (Sec. 6.1.1): the bids of one
/// auction round become an ST-MR-IA instance whose assignments are exactly the bids, and the
/// configured method of iq_alloc chooses the winners.
///
/// Mapping. Robots are the robots named in the bids, tasks the tasks bid for, in the caller's
/// order. Each bid m = (c, t) is an assignment with
///   U(m) = V[t] - cost(c, t),  cost(c, t) = cost^(c, t) / F(Q_c, Y_t)  (the bid's expected cost),
/// so a bid is beneficial iff U(m) > 0. The instance has no capability vectors (H = 0: Sec. 6.1.1
/// notes capabilities are not shared between coalitions, and executability was decided by the
/// robots), every bid's Cost(c, t) is an explicit coordination-cost entry, and every other
/// (coalition, task) pair gets Cost = max V * |c| >= V, i.e. U <= 0, so iq_alloc's assignment
/// space M holds the beneficial bids and nothing else. Of several bids for the same coalition and
/// task the cheapest is kept (ties: the smaller leader id). The winners are a set packing: a robot
/// and a task appear in at most one of them.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "iq/alloc/greedy.hpp"

namespace iq::auction {

/// One coalition bid, as the auctioneer uses it.
struct CandidateBid {
  std::string task_id;
  std::string leader;
  std::vector<std::string> members;  ///< leader included
  double reward{0.0};                ///< V[t], the auctioneer's reward for the task
  double expected_cost{0.0};
  double utility() const { return reward - expected_cost; }
};

/// How the winners are chosen.
struct BidAllocationOptions {
  alloc::Method method{alloc::Method::kResourceCentricApprox};
  bool optimum{false};                ///< the CBC optimum instead of `method`
  double optimum_time_limit_s{10.0};  ///< CBC time limit (0: none)
  /// Tie-breaking order of robots: 0 sorts them by id; any other value shuffles them with a
  /// std::mt19937_64 seeded with it. iq_alloc breaks ties by task order, then coalition order.
  std::uint64_t seed{0};
};

/// The winners of one round.
struct BidAllocationResult {
  std::vector<int> winners;  ///< indices into the bids, in the order the method took them
  double total_utility{0.0};
  int beneficial_bids{0};    ///< bids with U > 0 that reached the allocation
  int robots{0};
  int assignments{0};        ///< |M| of the instance (distinct beneficial (coalition, task) pairs)
  bool proven_optimal{false};  ///< optimum only
  double bound{0.0};           ///< optimum only: CBC's upper bound
  std::string method;          ///< "au", "mu", "rc", "rca" or "opt"
};

/// Chooses winners among `bids` for the tasks `task_order` (bids for other tasks are ignored).
/// Throws std::invalid_argument for a bid with more than alloc::kMaxRobots robots in total, bad
/// members or a non-positive reward. Complexity: building M enumerates the coalitions of up to
/// k robots over the bidders, O(|C| |T|) with k the largest bid coalition; then the method's own
/// complexity (greedy.hpp, optimum.hpp).
BidAllocationResult AllocateBids(const std::vector<CandidateBid>& bids,
                                 const std::vector<std::string>& task_order,
                                 const BidAllocationOptions& options);

}  // namespace iq::auction
