#include "iq/alloc/assignment_space.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "iq/alloc/memory.hpp"

namespace iq::alloc {
namespace {

double Binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

}  // namespace

CoalitionTable::CoalitionTable(int num_robots, int k) {
  member_begin_.push_back(0);
  if (num_robots <= 0 || k <= 0) return;
  n_ = num_robots;
  k_ = std::min(k, num_robots);
  // G(m, j) = sum_{i <= j} C(m, i): lists of at most j elements (the empty one included) drawn
  // from m elements; the block of element y at depth `level` holds G(n - 1 - y, k - 1 - level).
  auto lists = [](int m, int j) {
    double g = 0.0;
    for (int i = 0; i <= j; ++i) g += Binomial(m, i);
    return static_cast<int>(g + 0.5);
  };
  prefix_.assign(static_cast<std::size_t>(k_) * (n_ + 1), 0);
  for (int level = 0; level < k_; ++level) {
    int* row = prefix_.data() + static_cast<std::size_t>(level) * (n_ + 1);
    for (int y = 0; y < n_; ++y) row[y + 1] = row[y] + lists(n_ - 1 - y, k_ - 1 - level);
  }
  std::vector<int> stack;
  // Depth-first enumeration in lexicographic order of sorted index lists.
  auto emit = [&]() {
    std::uint64_t m = 0;
    for (const int i : stack) m |= std::uint64_t{1} << i;
    id_of_.emplace(m, static_cast<int>(masks_.size()));
    masks_.push_back(m);
    members_.insert(members_.end(), stack.begin(), stack.end());
    member_begin_.push_back(members_.size());
  };
  stack.push_back(0);
  while (!stack.empty()) {
    emit();
    if (static_cast<int>(stack.size()) < k && stack.back() + 1 < num_robots) {
      stack.push_back(stack.back() + 1);  // extend
      continue;
    }
    // advance: increment the last element, popping exhausted positions
    while (!stack.empty() && stack.back() + 1 >= num_robots) stack.pop_back();
    if (!stack.empty()) ++stack.back();
  }
}

int CoalitionTable::RankOf(std::uint64_t mask) const {
  int id = -1;
  int start = 0;
  const int* row = prefix_.data();
  for (std::uint64_t m = mask; m != 0; m &= m - 1, row += n_ + 1) {
    const int a = __builtin_ctzll(m);
    id += row[a] - row[start] + 1;
    start = a + 1;
  }
  return id;
}

int CoalitionTable::IdOf(std::uint64_t mask) const {
  const auto it = id_of_.find(mask);
  return it == id_of_.end() ? -1 : it->second;
}

void CoalitionTable::BuildSubsets() const {
  if (!subset_begin_.empty()) return;
  subset_begin_.reserve(masks_.size() + 1);
  subset_begin_.push_back(0);
  for (std::size_t c = 0; c < masks_.size(); ++c) {
    const std::uint64_t full = masks_[c];
    // every non-empty sub-mask of full: odd sizes, then even sizes
    for (const int parity : {1, 0}) {
      for (std::uint64_t s = full; s != 0; s = (s - 1) & full) {
        if (__builtin_popcountll(s) % 2 == parity) subset_ids_.push_back(RankOf(s));
      }
      if (parity == 1) subset_split_.push_back(subset_ids_.size());
    }
    subset_begin_.push_back(subset_ids_.size());
  }
}

AssignmentSpace::AssignmentSpace(const Problem& problem, std::size_t max_coalitions,
                                 std::size_t memory_budget)
    : problem_(&problem), coalitions_(0, 0) {
  const int n = problem.num_robots();
  const int k = problem.effective_k();
  if (n > kMaxRobots) {
    throw std::length_error("the instance has " + std::to_string(n) + " robots; the mask-based assignment space "
                            "holds at most " + std::to_string(kMaxRobots) + " (FleetSpace holds more)");
  }
  double count = 0.0;
  for (int s = 1; s <= k; ++s) count += Binomial(n, s);
  if (count > static_cast<double>(max_coalitions)) {
    throw std::length_error("the instance has " + std::to_string(static_cast<long long>(count)) +
                            " coalitions of size <= " + std::to_string(k) + ", more than the limit " +
                            std::to_string(max_coalitions));
  }
  const std::size_t budget = ResolveMemoryBudget(memory_budget);
  // The coalition table: mask, member offset, members, hash entry (~48 bytes), subset ids of RC.
  const double table_bytes = count * (8.0 + 8.0 + 4.0 * k + 48.0);
  CheckMemory(table_bytes, budget,
              "the coalition table of " + std::to_string(static_cast<long long>(count)) + " coalitions");
  // Each assignment is held twice while the space is built (per task, then merged).
  const double per_assignment = 2.0 * sizeof(Assignment);
  const double pairs = count * problem.num_tasks();
  const std::size_t max_assignments =
      static_cast<std::size_t>(std::max(0.0, (static_cast<double>(budget) - table_bytes) / per_assignment));
  std::size_t found = 0;
  coalitions_ = CoalitionTable(n, k);
  const int h = problem.num_capabilities();
  const int num_tasks = problem.num_tasks();
  std::vector<double> base(num_tasks);  // V[l] - sum_h P_l[h] W[h]
  for (int l = 0; l < num_tasks; ++l) base[l] = problem.tasks[l].reward - problem.CapabilityCost(l);

  std::vector<std::vector<Assignment>> per_task(num_tasks);
  std::vector<double> sum(h);
  for (int c = 0; c < coalitions_.size(); ++c) {
    std::fill(sum.begin(), sum.end(), 0.0);
    for (const int* r = coalitions_.members_begin(c); r != coalitions_.members_end(c); ++r) {
      const std::vector<double>& b = problem.robots[*r].capabilities;
      for (int j = 0; j < h; ++j) sum[j] += b[j];
    }
    const int size = coalitions_.coalition_size(c);
    const std::uint64_t mask = coalitions_.mask(c);
    for (int l = 0; l < num_tasks; ++l) {
      const std::vector<double>& p = problem.tasks[l].requirements;
      bool ok = true;
      for (int j = 0; j < h && ok; ++j) ok = sum[j] + kCapabilityTolerance >= p[j];
      if (!ok) continue;
      const double u = base[l] - problem.CoordinationCost(mask, size, l);
      if (u > 0.0) {
        if (++found > max_assignments) {
          const double done = static_cast<double>(c + 1) / coalitions_.size();
          CheckMemory(table_bytes + per_assignment * std::max(static_cast<double>(found), found / done),
                      budget,
                      "the assignment space (" + std::to_string(found) + " assignments found in the first " +
                          std::to_string(c + 1) + " of " + std::to_string(coalitions_.size()) +
                          " coalitions, " + std::to_string(static_cast<long long>(pairs)) +
                          " coalition-task pairs in all; estimate extrapolated)");
        }
        per_task[l].push_back(Assignment{l, c, mask, size, u});
      }
    }
  }
  task_begin_.assign(num_tasks + 1, 0);
  for (int l = 0; l < num_tasks; ++l) {
    task_begin_[l] = static_cast<int>(assignments_.size());
    assignments_.insert(assignments_.end(), per_task[l].begin(), per_task[l].end());
  }
  task_begin_[num_tasks] = static_cast<int>(assignments_.size());
}

}  // namespace iq::alloc
