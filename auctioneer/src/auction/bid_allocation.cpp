#include "iq/auction/bid_allocation.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

#include "iq/alloc/allocation.hpp"
#include "iq/alloc/assignment_space.hpp"
#include "iq/alloc/optimum.hpp"
#include "iq/alloc/problem.hpp"

namespace iq::auction {

namespace {

/// Coalitions the instance would enumerate beyond which the direct fallback is used.
constexpr double kMaxCoalitions = 2.0e6;

double Binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

/// MaxUtility (Sec. 5.2.2) directly over the bids, for rounds whose coalition space is too large
/// to enumerate: best utility first (ties: smaller index), skipping conflicts. O(|B| log |B| + |B| k).
std::vector<int> DirectMaxUtility(const std::vector<CandidateBid>& bids, const std::vector<int>& keep) {
  std::vector<int> order = keep;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return bids[a].utility() > bids[b].utility(); });
  std::set<std::string> used_robots, used_tasks;
  std::vector<int> chosen;
  for (const int b : order) {
    if (used_tasks.count(bids[b].task_id)) continue;
    bool free = true;
    for (const auto& r : bids[b].members) free = free && !used_robots.count(r);
    if (!free) continue;
    chosen.push_back(b);
    used_tasks.insert(bids[b].task_id);
    used_robots.insert(bids[b].members.begin(), bids[b].members.end());
  }
  return chosen;
}

}  // namespace

BidAllocationResult AllocateBids(const std::vector<CandidateBid>& bids,
                                 const std::vector<std::string>& task_order,
                                 const BidAllocationOptions& options) {
  BidAllocationResult result;
  result.method = options.optimum ? "opt" : alloc::MethodName(options.method);
  std::map<std::string, int> task_index;
  for (const auto& t : task_order) task_index.emplace(t, static_cast<int>(task_index.size()));

  // Beneficial bids, one per (task, coalition): the cheapest, then the smaller leader id.
  std::map<std::pair<std::string, std::vector<std::string>>, int> best;
  for (int b = 0; b < static_cast<int>(bids.size()); ++b) {
    const CandidateBid& bid = bids[b];
    if (!task_index.count(bid.task_id)) continue;
    if (!(bid.reward > 0.0)) throw std::invalid_argument("bid for '" + bid.task_id + "' with reward <= 0");
    if (bid.members.empty()) throw std::invalid_argument("bid for '" + bid.task_id + "' without members");
    if (!(bid.utility() > 0.0)) continue;
    std::vector<std::string> key = bid.members;
    std::sort(key.begin(), key.end());
    if (std::adjacent_find(key.begin(), key.end()) != key.end()) {
      throw std::invalid_argument("bid for '" + bid.task_id + "' lists a member twice");
    }
    auto [it, fresh] = best.emplace(std::make_pair(bid.task_id, key), b);
    if (!fresh) {
      const CandidateBid& old = bids[it->second];
      if (bid.expected_cost < old.expected_cost ||
          (bid.expected_cost == old.expected_cost && bid.leader < old.leader)) {
        it->second = b;
      }
    }
  }
  std::vector<int> keep;
  for (const auto& [key, b] : best) keep.push_back(b);
  std::sort(keep.begin(), keep.end());
  result.beneficial_bids = static_cast<int>(keep.size());
  if (keep.empty()) return result;

  // Robots (sorted, or shuffled by the seed) and tasks (caller's order) of the instance.
  std::set<std::string> robot_set;
  int k = 1;
  for (const int b : keep) {
    robot_set.insert(bids[b].members.begin(), bids[b].members.end());
    k = std::max(k, static_cast<int>(bids[b].members.size()));
  }
  std::vector<std::string> robots(robot_set.begin(), robot_set.end());
  if (options.seed != 0) {
    std::mt19937_64 rng(options.seed);
    std::shuffle(robots.begin(), robots.end(), rng);
  }
  result.robots = static_cast<int>(robots.size());
  double coalitions = 0.0;
  for (int s = 1; s <= std::min<int>(k, static_cast<int>(robots.size())); ++s) {
    coalitions += Binomial(static_cast<int>(robots.size()), s);
  }
  if (robots.size() > static_cast<std::size_t>(alloc::kMaxRobots) || coalitions > kMaxCoalitions) {
    result.winners = DirectMaxUtility(bids, keep);
    result.method = "mu-direct";
    result.assignments = static_cast<int>(keep.size());
    for (const int b : result.winners) result.total_utility += bids[b].utility();
    return result;
  }
  std::map<std::string, int> robot_index;
  for (std::size_t i = 0; i < robots.size(); ++i) robot_index[robots[i]] = static_cast<int>(i);

  std::vector<int> used_task(task_order.size(), -1);  // task_order index -> problem task index
  std::vector<std::string> problem_tasks;
  for (const auto& t : task_order) {
    for (const int b : keep) {
      if (bids[b].task_id == t) {
        used_task[task_index[t]] = static_cast<int>(problem_tasks.size());
        problem_tasks.push_back(t);
        break;
      }
    }
  }

  alloc::Problem problem;
  double max_reward = 0.0;
  for (const auto& r : robots) problem.robots.push_back(alloc::Robot{r, {}});
  for (const auto& t : problem_tasks) {
    double reward = 0.0;
    for (const int b : keep) {
      if (bids[b].task_id == t) reward = bids[b].reward;
    }
    problem.tasks.push_back(alloc::Task{t, {}, reward});
    max_reward = std::max(max_reward, reward);
  }
  problem.max_coalition_size = k;
  problem.coordination_cost_per_robot = max_reward;  // U <= 0 for every pair nobody bid
  std::map<std::pair<int, std::uint64_t>, int> bid_of;
  for (const int b : keep) {
    alloc::CoordinationCostEntry e;
    e.task = used_task[task_index[bids[b].task_id]];
    std::uint64_t mask = 0;
    for (const auto& m : bids[b].members) {
      e.robots.push_back(robot_index[m]);
      mask |= std::uint64_t{1} << robot_index[m];
    }
    e.cost = bids[b].expected_cost;
    bid_of[{e.task, mask}] = b;
    problem.coordination_costs.push_back(std::move(e));
  }
  problem.Validate();

  const alloc::AssignmentSpace space(problem);
  result.assignments = space.size();
  alloc::Allocation allocation;
  if (options.optimum) {
    alloc::OptimumOptions o;
    o.time_limit_seconds = options.optimum_time_limit_s;
    const alloc::OptimumResult r = alloc::SolveOptimum(space, false, o);
    allocation = r.allocation;
    result.proven_optimal = r.proven_optimal;
    result.bound = r.bound;
  } else {
    allocation = alloc::SolveGreedy(space, options.method);
  }
  for (const auto& a : allocation.assignments) {
    std::uint64_t mask = 0;
    for (const int r : a.robots) mask |= std::uint64_t{1} << r;
    const auto it = bid_of.find({a.task, mask});
    if (it == bid_of.end()) {
      throw std::logic_error("the allocation chose a coalition nobody bid for task '" +
                             problem.tasks[a.task].id + "'");
    }
    result.winners.push_back(it->second);
    result.total_utility += bids[it->second].utility();
  }
  return result;
}

}  // namespace iq::auction
