#include "iq/alloc/allocation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace iq::alloc {

Allocation MakeAllocation(const AssignmentSpace& space, const std::vector<int>& chosen, bool td) {
  const Problem& pb = space.problem();
  Allocation out;
  std::vector<char> assigned(pb.tasks.size(), 0);
  for (const int m : chosen) assigned[space[m].task] = 1;
  const DependencyModel deps(pb);
  for (const int m : chosen) {
    const Assignment& a = space[m];
    ChosenAssignment c;
    c.task = a.task;
    const CoalitionTable& ct = space.coalitions();
    c.robots.assign(ct.members_begin(a.coalition), ct.members_end(a.coalition));
    c.utility = a.utility;
    if (td) c.utility += deps.EffectiveReward(a.task, assigned) - pb.tasks[a.task].reward;
    out.total_utility += c.utility;
    out.assignments.push_back(std::move(c));
  }
  return out;
}

std::string CheckAllocation(const Problem& problem, const Allocation& allocation) {
  std::vector<char> robot_used(problem.robots.size(), 0), task_used(problem.tasks.size(), 0);
  std::ostringstream os;
  for (std::size_t i = 0; i < allocation.assignments.size(); ++i) {
    const ChosenAssignment& a = allocation.assignments[i];
    if (a.task < 0 || a.task >= problem.num_tasks()) {
      os << "assignment " << i << ": task index " << a.task << " out of range";
      return os.str();
    }
    if (task_used[a.task]) {
      os << "task " << problem.tasks[a.task].id << " assigned twice";
      return os.str();
    }
    task_used[a.task] = 1;
    if (a.robots.empty() || static_cast<int>(a.robots.size()) > problem.max_coalition_size) {
      os << "task " << problem.tasks[a.task].id << ": coalition of " << a.robots.size()
         << " robots (k = " << problem.max_coalition_size << ")";
      return os.str();
    }
    std::vector<double> sum(problem.capability_costs.size(), 0.0);
    for (const int r : a.robots) {
      if (r < 0 || r >= problem.num_robots()) {
        os << "robot index " << r << " out of range";
        return os.str();
      }
      if (robot_used[r]) {
        os << "robot " << problem.robots[r].id << " used twice";
        return os.str();
      }
      robot_used[r] = 1;
      for (std::size_t h = 0; h < sum.size(); ++h) sum[h] += problem.robots[r].capabilities[h];
    }
    for (std::size_t h = 0; h < sum.size(); ++h) {
      if (sum[h] + kCapabilityTolerance < problem.tasks[a.task].requirements[h]) {
        os << "task " << problem.tasks[a.task].id << ": coalition lacks capability " << h;
        return os.str();
      }
    }
  }
  return {};
}

Allocation SolveGreedy(const AssignmentSpace& space, Method method) {
  GreedySolver solver(space);
  return MakeAllocation(space, solver.Run(method).chosen, false);
}

Allocation SolveWithDependencies(const AssignmentSpace& space, Method method) {
  const Problem& pb = space.problem();
  const int nt = pb.num_tasks();
  const DependencyModel deps(pb);
  GreedySolver solver(space);
  std::vector<char> assigned(nt, 0);
  std::uint64_t used = 0;
  std::vector<int> chosen_all;
  std::vector<double> full_score(static_cast<std::size_t>(space.size()), 0.0);
  std::vector<int> remaining, range_begin(nt + 1), range_end(nt + 1), candidates;
  std::vector<std::vector<int>> sets;

  while (true) {
    remaining.clear();
    for (int l = 0; l < nt; ++l) {
      range_begin[l] = static_cast<int>(remaining.size());
      if (!assigned[l]) {
        for (int m = space.task_begin(l); m < space.task_begin(l + 1); ++m) {
          if ((space[m].mask & used) == 0) remaining.push_back(m);
        }
      }
      range_end[l] = static_cast<int>(remaining.size());
    }
    if (remaining.empty()) break;
    const std::vector<double> scores = solver.Score(method, remaining);
    for (std::size_t i = 0; i < remaining.size(); ++i) full_score[remaining[i]] = scores[i];

    double best_quality = -std::numeric_limits<double>::infinity();
    std::vector<int> best;
    for (int t = 0; t < nt; ++t) {
      if (assigned[t]) continue;
      sets.clear();
      sets.push_back({t});
      for (const int d : deps.of(t).precedence) {
        std::vector<int> s{t};
        for (const int u : pb.dependencies[d].tasks) {
          if (!assigned[u]) s.push_back(u);
        }
        std::sort(s.begin(), s.end());
        if (std::find(sets.begin(), sets.end(), s) == sets.end()) sets.push_back(std::move(s));
      }
      for (const std::vector<int>& s : sets) {
        candidates.clear();
        for (const int u : s) {
          candidates.insert(candidates.end(), remaining.begin() + range_begin[u],
                            remaining.begin() + range_end[u]);
        }
        if (candidates.empty()) continue;
        const GreedyResult sub = solver.Run(method, candidates);
        double quality = 0.0;
        std::vector<char> tentative = assigned;
        for (const int m : sub.chosen) {
          const Assignment& a = space[m];
          const double delta = deps.Influence(a.task, tentative);
          tentative[a.task] = 1;
          const double divisor = method == Method::kAverageUtility ? a.size : 1.0;
          quality += full_score[m] + delta / divisor;
        }
        if (best.empty() ||
            quality > best_quality + kTieTolerance * (1.0 + std::abs(best_quality))) {
          best_quality = quality;
          best = sub.chosen;
        }
      }
    }
    if (best.empty()) break;
    for (const int m : best) {
      assigned[space[m].task] = 1;
      used |= space[m].mask;
      chosen_all.push_back(m);
    }
  }
  return MakeAllocation(space, chosen_all, true);
}

}  // namespace iq::alloc
