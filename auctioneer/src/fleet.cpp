#include "iq/alloc/fleet.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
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

double CoalitionCount(int n, int k) {
  double count = 0.0;
  for (int s = 1; s <= k; ++s) count += Binomial(n, s);
  return count;
}

/// Bytes per coalition: members, size, task bitset, robot index entries, the solver's flag.
double CoalitionBytes(int k, int words) { return 2.0 * k + 1.0 + 8.0 * words + 4.0 * k + 1.0; }

/// Bytes per assignment while the space is built: 12, times 2 for the growth of the vectors.
constexpr double kAssignmentBuildBytes = 24.0;

}  // namespace

double FleetSpace::EstimateBytes(const Problem& problem) {
  const int k = std::max(0, problem.effective_k());
  const int nt = problem.num_tasks();
  const double count = CoalitionCount(problem.num_robots(), k);
  return count * CoalitionBytes(k, (nt + 63) / 64) + count * nt * kAssignmentBuildBytes;
}

FleetSpace::FleetSpace(const Problem& problem, std::size_t memory_budget) : problem_(&problem) {
  const int n = problem.num_robots();
  const int nt = problem.num_tasks();
  const int h = problem.num_capabilities();
  k_ = std::max(0, problem.effective_k());
  words_ = (nt + 63) / 64;
  task_coalitions_.resize(nt);
  task_utilities_.resize(nt);
  base_.resize(nt);
  for (int l = 0; l < nt; ++l) base_[l] = problem.tasks[l].reward - problem.CapabilityCost(l);
  robot_begin_.assign(static_cast<std::size_t>(n) + 1, 0);
  if (n <= 0 || k_ <= 0) return;

  const double count = CoalitionCount(n, k_);
  const std::string what = std::to_string(static_cast<long long>(count)) + " coalitions of up to " +
                           std::to_string(k_) + " of " + std::to_string(n) + " robots";
  if (count > static_cast<double>(std::numeric_limits<std::uint32_t>::max())) {
    throw std::length_error("the instance has " + what + ", more than 2^32 - 1");
  }
  n_ = n;
  // G(m, j) = sum_{i <= j} C(m, i); the block of element y at depth `level` holds
  // G(n - 1 - y, k - 1 - level) coalitions (as CoalitionTable).
  auto lists = [](int m, int j) {
    double g = 0.0;
    for (int i = 0; i <= j; ++i) g += Binomial(m, i);
    return static_cast<std::int64_t>(g + 0.5);
  };
  prefix_.assign(static_cast<std::size_t>(k_) * (n + 1), 0);
  for (int level = 0; level < k_; ++level) {
    std::int64_t* row = prefix_.data() + static_cast<std::size_t>(level) * (n + 1);
    for (int y = 0; y < n; ++y) row[y + 1] = row[y] + lists(n - 1 - y, k_ - 1 - level);
  }
  const std::size_t budget = ResolveMemoryBudget(memory_budget);
  const double table_bytes = count * CoalitionBytes(k_, words_);
  CheckMemory(table_bytes, budget, "the coalition tables of " + what);
  const std::size_t nc = static_cast<std::size_t>(count + 0.5);
  const double room = (static_cast<double>(budget) - table_bytes) / kAssignmentBuildBytes;
  const std::size_t max_found = static_cast<std::size_t>(std::max(0.0, room));

  sizes_.reserve(nc);
  members_.reserve(nc * k_);
  does_.assign(nc * words_, 0);
  std::vector<double> sums(static_cast<std::size_t>(k_) * std::max(h, 1), 0.0);
  std::vector<int> stack;
  std::vector<std::uint16_t> m16(k_);
  // Depth-first in lexicographic order of the sorted member lists, as CoalitionTable. The sums of
  // depth d are those of depth d - 1 plus the capabilities of the member at d: the additions
  // 0 + b_0 + b_1 + ... of AssignmentSpace, in its order, so the same doubles.
  auto emit = [&]() {
    const std::size_t c = sizes_.size();
    const int depth = static_cast<int>(stack.size()) - 1;
    const std::vector<double>& b = problem.robots[stack.back()].capabilities;
    double* s = sums.data() + static_cast<std::size_t>(depth) * h;
    const double* prev = depth > 0 ? s - h : nullptr;
    for (int j = 0; j < h; ++j) s[j] = (prev ? prev[j] : 0.0) + b[j];
    const int size = depth + 1;
    sizes_.push_back(static_cast<std::uint8_t>(size));
    for (int i = 0; i < k_; ++i) {
      m16[i] = i < size ? static_cast<std::uint16_t>(stack[i]) : 0;
      members_.push_back(m16[i]);
    }
    std::uint64_t* bits = does_.data() + c * words_;
    for (int l = 0; l < nt; ++l) {
      const std::vector<double>& p = problem.tasks[l].requirements;
      bool ok = true;
      for (int j = 0; j < h && ok; ++j) ok = s[j] + kCapabilityTolerance >= p[j];
      if (!ok) continue;
      const double u = base_[l] - problem.CoordinationCost(m16.data(), size, l);
      if (!(u > 0.0)) continue;
      if (++size_ > max_found) {
        const double done = static_cast<double>(c + 1) / static_cast<double>(nc);
        CheckMemory(table_bytes + kAssignmentBuildBytes * std::max(static_cast<double>(size_), size_ / done),
                    budget,
                    "the assignment space of " + what + " and " + std::to_string(nt) + " tasks (" +
                        std::to_string(size_) + " assignments found in the first " + std::to_string(c + 1) +
                        " coalitions; estimate extrapolated)");
      }
      task_coalitions_[l].push_back(static_cast<std::uint32_t>(c));
      task_utilities_[l].push_back(u);
      bits[l >> 6] |= std::uint64_t{1} << (l & 63);
    }
  };
  stack.push_back(0);
  while (!stack.empty()) {
    emit();
    if (static_cast<int>(stack.size()) < k_ && stack.back() + 1 < n) {
      stack.push_back(stack.back() + 1);
      continue;
    }
    while (!stack.empty() && stack.back() + 1 >= n) stack.pop_back();
    if (!stack.empty()) ++stack.back();
  }
  // robot -> coalitions, in increasing coalition id.
  for (std::size_t c = 0; c < sizes_.size(); ++c) {
    for (int i = 0; i < sizes_[c]; ++i) ++robot_begin_[members_[c * k_ + i] + 1];
  }
  for (int r = 0; r < n; ++r) robot_begin_[r + 1] += robot_begin_[r];
  robot_coalitions_.resize(robot_begin_[n]);
  std::vector<std::size_t> fill(robot_begin_.begin(), robot_begin_.end() - 1);
  for (std::size_t c = 0; c < sizes_.size(); ++c) {
    for (int i = 0; i < sizes_[c]; ++i) robot_coalitions_[fill[members_[c * k_ + i]]++] = static_cast<std::uint32_t>(c);
  }
}

int FleetSpace::IdOf(const std::uint16_t* members, int size) const {
  std::int64_t id = -1;
  int start = 0;
  for (int level = 0; level < size; ++level) {
    const std::int64_t* row = prefix_.data() + static_cast<std::size_t>(level) * (n_ + 1);
    id += row[members[level]] - row[start] + 1;
    start = members[level] + 1;
  }
  return static_cast<int>(id);
}

double FleetSpace::Utility(int c, int l) const {
  return base_[l] - problem_->CoordinationCost(members(c), coalition_size(c), l);
}

std::size_t FleetSpace::bytes() const {
  std::size_t b = sizes_.capacity() + members_.capacity() * 2 + does_.capacity() * 8 +
                  robot_begin_.capacity() * sizeof(std::size_t) + robot_coalitions_.capacity() * 4 +
                  base_.capacity() * 8;
  for (std::size_t l = 0; l < task_coalitions_.size(); ++l) {
    b += task_coalitions_[l].capacity() * 4 + task_utilities_[l].capacity() * 8;
  }
  return b;
}

FleetResult RunFleetGreedy(const FleetSpace& space, Method method) {
  if (method != Method::kAverageUtility && method != Method::kMaxUtility &&
      method != Method::kResourceCentricApprox) {
    throw std::invalid_argument("the fleet greedy runs au, mu and rca, not " + MethodName(method));
  }
  const Problem& pb = space.problem();
  const int nt = pb.num_tasks();
  const int nr = pb.num_robots();
  const int words = space.task_words();
  const bool rca = method == Method::kResourceCentricApprox;
  CheckMemory(12.0 * static_cast<double>(space.size()) + space.num_coalitions() +
                  (rca ? 24.0 * static_cast<double>(nr) * nt : 0.0),
              0, "the fleet greedy's working copy of " + std::to_string(space.size()) + " assignments");

  FleetResult result;
  // The remaining assignments of each task, compacted whenever the task is scanned.
  std::vector<std::vector<std::uint32_t>> coal(nt);
  std::vector<std::vector<double>> util(nt);
  std::vector<int> n_task(nt);
  long live = 0;
  for (int l = 0; l < nt; ++l) {
    coal[l] = space.task_coalitions(l);
    util[l] = space.task_utilities(l);
    n_task[l] = static_cast<int>(coal[l].size());
    live += n_task[l];
  }
  std::vector<std::uint8_t> dead(static_cast<std::size_t>(space.num_coalitions()), 0);
  std::vector<std::uint64_t> task_alive(static_cast<std::size_t>(words), 0);
  for (int l = 0; l < nt; ++l) task_alive[l >> 6] |= std::uint64_t{1} << (l & 63);

  // RCA: |M_il|, and SU_il as an unevaluated sum hi + lo (double-double), robot-major. The first
  // sums add the utilities in coalition order, as GreedySolver::RhoApprox does.
  std::vector<int> n_rt;
  std::vector<double> su_hi, su_lo, expected(static_cast<std::size_t>(nr), 0.0);
  if (rca) {
    n_rt.assign(static_cast<std::size_t>(nr) * nt, 0);
    su_hi.assign(static_cast<std::size_t>(nr) * nt, 0.0);
    su_lo.assign(static_cast<std::size_t>(nr) * nt, 0.0);
    for (int l = 0; l < nt; ++l) {
      for (std::size_t i = 0; i < coal[l].size(); ++i) {
        const int c = static_cast<int>(coal[l][i]);
        const std::uint16_t* m = space.members(c);
        for (int j = 0; j < space.coalition_size(c); ++j) {
          const std::size_t idx = static_cast<std::size_t>(m[j]) * nt + l;
          ++n_rt[idx];
          su_hi[idx] += util[l][i];
        }
      }
    }
  }

  auto score = [&](int c, double u) {
    switch (method) {
      case Method::kAverageUtility: return u / space.coalition_size(c);
      case Method::kMaxUtility: return u;
      default: {
        double loss = 0.0;
        const std::uint16_t* m = space.members(c);
        for (int j = 0; j < space.coalition_size(c); ++j) loss += expected[m[j]];
        return u - loss;
      }
    }
  };
  // ub[l]: AU/MU the largest score of task l at its last scan; RCA its largest U then.
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  std::vector<double> ub(nt, kNone), bound(nt), task_best(nt);
  for (int l = 0; l < nt; ++l) {
    for (std::size_t i = 0; i < coal[l].size(); ++i) {
      ub[l] = std::max(ub[l], rca ? util[l][i] : score(static_cast<int>(coal[l][i]), util[l][i]));
    }
  }
  std::vector<int> order, scanned;
  order.reserve(nt);

  while (live > 0) {
    double e_min = 0.0;
    if (rca) {
      // Eq. 5.24 as GreedySolver::RhoApprox evaluates it.
      e_min = std::numeric_limits<double>::infinity();
      for (int i = 0; i < nr; ++i) {
        double num = 0.0;
        long den = 0;
        for (int l = 0; l < nt; ++l) {
          const std::size_t idx = static_cast<std::size_t>(i) * nt + l;
          if (n_rt[idx] == 0) continue;
          num += static_cast<double>(n_rt[idx]) / n_task[l] * (su_hi[idx] + su_lo[idx]);
          den += n_rt[idx];
        }
        expected[i] = den > 0 ? num / static_cast<double>(den) : 0.0;
        if (den > 0) e_min = std::min(e_min, expected[i]);
      }
    }
    order.clear();
    for (int l = 0; l < nt; ++l) {
      if (n_task[l] == 0 || !((task_alive[l >> 6] >> (l & 63)) & 1U)) continue;
      // Every remaining member has E >= e_min, a rounded sum of non-negative terms is at least
      // each term and rounding is monotone: no score of the task exceeds fl(ub - e_min).
      bound[l] = rca ? ub[l] - e_min : ub[l];
      order.push_back(l);
    }
    std::sort(order.begin(), order.end(), [&](int a, int b) { return bound[a] > bound[b]; });
    double best = kNone;
    double threshold = kNone;
    scanned.clear();
    for (const int l : order) {
      if (bound[l] < threshold) break;  // threshold only rises with best: nothing here can reach it
      std::vector<std::uint32_t>& cl = coal[l];
      std::vector<double>& ul = util[l];
      std::size_t w = 0;
      double tb = kNone, tu = kNone;
      for (std::size_t i = 0; i < cl.size(); ++i) {
        const std::uint32_t c = cl[i];
        if (dead[c]) continue;
        cl[w] = c;
        ul[w] = ul[i];
        tb = std::max(tb, score(static_cast<int>(c), ul[i]));
        tu = std::max(tu, ul[i]);
        ++w;
      }
      result.scanned += static_cast<long>(w);
      cl.resize(w);
      ul.resize(w);
      ub[l] = rca ? tu : tb;
      task_best[l] = tb;
      scanned.push_back(l);
      if (tb > best) {
        best = tb;
        threshold = best - kTieTolerance * (1.0 + std::abs(best));
      }
    }
    // The first assignment in (task, coalition) order whose score is within the tolerance.
    int pick_task = -1;
    for (const int l : scanned) {
      if (task_best[l] >= threshold && (pick_task < 0 || l < pick_task)) pick_task = l;
    }
    int pick = -1;
    double pick_score = 0.0;
    for (std::size_t i = 0; i < coal[pick_task].size(); ++i) {
      const double s = score(static_cast<int>(coal[pick_task][i]), util[pick_task][i]);
      if (s >= threshold) {
        pick = static_cast<int>(coal[pick_task][i]);
        pick_score = s;
        break;
      }
    }
    result.chosen.push_back(FleetChoice{pick_task, pick});
    result.scores.push_back(pick_score);

    // Remove the conflicts: the task, then every coalition sharing a robot.
    task_alive[pick_task >> 6] &= ~(std::uint64_t{1} << (pick_task & 63));
    live -= n_task[pick_task];
    n_task[pick_task] = 0;
    if (rca) {
      for (int r = 0; r < nr; ++r) {
        const std::size_t idx = static_cast<std::size_t>(r) * nt + pick_task;
        n_rt[idx] = 0;
        su_hi[idx] = su_lo[idx] = 0.0;
      }
    }
    const std::uint16_t* pm = space.members(pick);
    for (int j = 0; j < space.coalition_size(pick); ++j) {
      for (const std::uint32_t* p = space.robot_coalitions_begin(pm[j]); p != space.robot_coalitions_end(pm[j]); ++p) {
        const std::uint32_t c = *p;
        if (dead[c]) continue;
        dead[c] = 1;
        const std::uint64_t* does = space.tasks_of(static_cast<int>(c));
        const std::uint16_t* m = space.members(static_cast<int>(c));
        const int size = space.coalition_size(static_cast<int>(c));
        for (int wd = 0; wd < words; ++wd) {
          for (std::uint64_t bits = does[wd] & task_alive[wd]; bits != 0; bits &= bits - 1) {
            const int l = wd * 64 + __builtin_ctzll(bits);
            --n_task[l];
            --live;
            if (!rca) continue;
            const double u = space.Utility(static_cast<int>(c), l);
            for (int q = 0; q < size; ++q) {
              const std::size_t idx = static_cast<std::size_t>(m[q]) * nt + l;
              if (--n_rt[idx] == 0) {
                su_hi[idx] = su_lo[idx] = 0.0;  // no term left: the sum is exactly 0
                continue;
              }
              // TwoSum: hi + lo keeps the exact sum of the remaining terms (to ~1e-32).
              const double a = su_hi[idx];
              const double s = a - u;
              const double bb = s - a;
              su_lo[idx] += (a - (s - bb)) + (-u - bb);
              su_hi[idx] = s;
            }
          }
        }
      }
    }
  }
  return result;
}

Allocation SolveFleetGreedy(const FleetSpace& space, Method method) {
  const FleetResult r = RunFleetGreedy(space, method);
  Allocation out;
  for (const FleetChoice& ch : r.chosen) {
    ChosenAssignment a;
    a.task = ch.task;
    const std::uint16_t* m = space.members(ch.coalition);
    a.robots.assign(m, m + space.coalition_size(ch.coalition));
    a.utility = space.Utility(ch.coalition, ch.task);
    out.total_utility += a.utility;
    out.assignments.push_back(std::move(a));
  }
  return out;
}

}  // namespace iq::alloc
